#include "systems/primitives/delay_line.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {
namespace {

// Far beyond any actuator or sensing delay of interest at a millisecond period, and small enough
// that a typo cannot ask for a register beyond memory.
constexpr int kMaxDelaySteps = 100000;

Eigen::VectorXd Register(int delay_steps, const Eigen::VectorXd& initial_value) {
  if (delay_steps < 1 || delay_steps > kMaxDelaySteps) {
    throw std::invalid_argument("DelayLine: the delay must be 1 to " + std::to_string(kMaxDelaySteps) +
                                " periods, got " + std::to_string(delay_steps));
  }
  return initial_value.replicate(delay_steps, 1);
}

}  // namespace

DelayLine::DelayLine(double period_s, int delay_steps, const Eigen::VectorXd& initial_value)
    : LeafSystem("delay_line"),
      period_s_(period_s),
      delay_steps_(delay_steps),
      size_(static_cast<int>(initial_value.size())) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("DelayLine: the period must be a finite time > 0 s");
  }
  DeclareVectorInputPort("u", size_);
  const int group = DeclareDiscreteState(Register(delay_steps, initial_value));
  DeclareVectorOutputPort(
      "y", size_,
      [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0).head(size_); },
      Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, group, &DelayLine::Shift);
}

void DelayLine::SetRegister(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  if (context == nullptr) throw std::invalid_argument("DelayLine::SetRegister: context is null");
  ValidateContext(*context, "DelayLine::SetRegister");
  if (value.size() != size_) {
    throw std::invalid_argument("DelayLine::SetRegister: system '" + get_name() + "' delays signals of size " +
                                std::to_string(size_) + ", got a value of size " + std::to_string(value.size()));
  }
  context->SetDiscreteState(0, value.replicate(delay_steps_, 1));
}

void DelayLine::Shift(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  const Eigen::Map<const Eigen::VectorXd> current = context.get_discrete_state(0);
  const Eigen::Index kept = static_cast<Eigen::Index>(delay_steps_ - 1) * size_;
  next.head(kept) = current.segment(size_, kept);
  next.tail(size_) = get_input_port(0).Eval(context);
}

}  // namespace rcdpr::systems
