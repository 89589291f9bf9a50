#include "systems/primitives/rate_limiter.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::systems {

RateLimiter::RateLimiter(double period_s, double rate_per_s, const Eigen::VectorXd& initial_value)
    : LeafSystem("rate_limiter"), max_step_(rate_per_s * period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("RateLimiter: the period must be a finite time > 0 s");
  }
  if (!(rate_per_s > 0.0) || !std::isfinite(rate_per_s)) {
    throw std::invalid_argument("RateLimiter: the rate must be finite and > 0 per second");
  }
  const int size = static_cast<int>(initial_value.size());
  DeclareVectorInputPort("u", size);
  const int group = DeclareDiscreteState(initial_value);
  DeclareVectorOutputPort(
      "y", size, [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0); },
      Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, group, &RateLimiter::Step);
}

void RateLimiter::Step(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  const Eigen::Map<const Eigen::VectorXd> y = context.get_discrete_state(0);
  next = y + (get_input_port(0).Eval(context) - y).cwiseMax(-max_step_).cwiseMin(max_step_);
}

}  // namespace rcdpr::systems
