#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Samples its input every period and holds it: y(t) = u(t_k) for t_k <= t < t_k+1, with
// t_k = offset + k * period. Ports: input "u" (size n), output "y" (size n, no direct
// feedthrough: it reads the held value). State: discrete group 0, the held value (initially
// `initial_value`, zeros by default).
class ZeroOrderHold final : public LeafSystem {
 public:
  ZeroOrderHold(double period_s, int size, double offset_s = 0.0);
  ZeroOrderHold(double period_s, const Eigen::VectorXd& initial_value, double offset_s = 0.0);

  double period_s() const { return period_s_; }

 private:
  void Sample(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const;
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;

  double period_s_;
};

}  // namespace rcdpr::systems
