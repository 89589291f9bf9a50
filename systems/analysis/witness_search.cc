#include "systems/analysis/witness_search.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rcdpr::systems {

void WitnessSearch::SetWitnesses(std::vector<ContextWitness> witnesses) {
  witnesses_ = std::move(witnesses);
  const Eigen::Index n = static_cast<Eigen::Index>(witnesses_.size());
  for (Eigen::VectorXd* values : {&start_values_, &end_values_, &middle_values_}) values->resize(n);
  triggered_.clear();
  triggered_.reserve(witnesses_.size());
}

void WitnessSearch::Evaluate(Eigen::Ref<Eigen::VectorXd> values) const {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const ContextWitness& w = witnesses_[i];
    values[i] = w.witness->calc(*w.leaf);
    if (!std::isfinite(values[i])) {
      std::ostringstream message;
      message.precision(17);
      message << "WitnessSearch: witness '" << w.witness->name << "' of " << w.leaf->DescribeSystem() << " is "
              << values[i] << " at t = " << w.leaf->get_time() << " s";
      throw std::runtime_error(message.str());
    }
  }
}

bool WitnessSearch::EvaluateEnd() {
  Evaluate(end_values_);
  return AnyTriggered(start_values_, end_values_);
}

bool WitnessSearch::AnyTriggered(const Eigen::VectorXd& start, const Eigen::VectorXd& end) const {
  for (Eigen::Index i = 0; i < start.size(); ++i) {
    if (WitnessTriggers(witnesses_[i].witness->direction, start[i], end[i])) return true;
  }
  return false;
}

}  // namespace rcdpr::systems
