#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Clamps each element into [lower, upper]: y = min(max(u, lower), upper). Ports: input "u"
// (size n), output "y" (size n, direct feedthrough). Stateless.
class Saturation final : public LeafSystem {
 public:
  Saturation(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;

  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace rcdpr::systems
