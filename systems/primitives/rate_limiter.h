#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Follows its input no faster than a rate, element by element, sampled every period T:
//   y_{k+1} = y_k + clamp(u(t_k) - y_k, -r T, r T),
// so a step of the input becomes a ramp of slope r (starting at the sample that first sees it).
// Ports: input "u" (size n), output "y" (size n, no direct feedthrough). State: discrete group 0,
// y (initially `initial_value`).
class RateLimiter final : public LeafSystem {
 public:
  // `rate_per_s`: r, the same unit as u per second, > 0.
  RateLimiter(double period_s, double rate_per_s, const Eigen::VectorXd& initial_value);

 private:
  void Step(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const;

  double max_step_;
};

}  // namespace rcdpr::systems
