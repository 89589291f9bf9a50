#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// A first-order lag per element, in continuous time: time_constant dy/dt = u - y, so that a step
// of the input is followed as y(t) = u + (y_0 - u) exp(-t / time_constant). Ports: input "u"
// (size n), output "y" (size n, no direct feedthrough: it reads the state). State: continuous, y
// (initially `initial_value`).
class FirstOrderLag final : public LeafSystem {
 public:
  FirstOrderLag(double time_constant_s, const Eigen::VectorXd& initial_value);

  double time_constant_s() const { return time_constant_s_; }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override;

  double time_constant_s_;
};

}  // namespace rcdpr::systems
