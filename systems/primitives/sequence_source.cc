#include "systems/primitives/sequence_source.h"

#include <sstream>
#include <stdexcept>

#include "systems/framework/context.h"

namespace rcdpr::systems {

SequenceSource::SequenceSource(const std::string& output_name, std::vector<Eigen::VectorXd> values, double period_s,
                               const Eigen::VectorXd& initial_value)
    : LeafSystem("sequence_source"),
      values_(std::move(values)),
      period_s_(period_s),
      size_(static_cast<int>(initial_value.size())) {
  if (!(period_s > 0.0)) throw std::invalid_argument("SequenceSource: the period must be positive");
  for (std::size_t k = 0; k < values_.size(); ++k) {
    if (values_[k].size() != size_) {
      std::ostringstream message;
      message << "SequenceSource: value " << k << " has size " << values_[k].size() << ", the initial value " << size_;
      throw std::invalid_argument(message.str());
    }
  }
  Eigen::VectorXd state(size_ + 1);
  state << initial_value, 0.0;
  const int group = DeclareDiscreteState(state);
  const int size = size_;
  DeclareVectorOutputPort(
      output_name, size,
      [size](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0).head(size); },
      Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, group, &SequenceSource::Advance);
}

void SequenceSource::Advance(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  const auto index = static_cast<std::size_t>(next[size_]);
  if (index >= values_.size()) {
    std::ostringstream message;
    message << "SequenceSource '" << get_name() << "': its " << values_.size()
            << " values end before the event at t = " << context.get_time() << " s (period " << period_s_ << " s)";
    throw std::runtime_error(message.str());
  }
  next.head(size_) = values_[index];
  next[size_] = static_cast<double>(index + 1);
}

}  // namespace rcdpr::systems
