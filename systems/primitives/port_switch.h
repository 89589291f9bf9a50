#pragma once

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Passes one of two signals: y = (select > 0.5) ? u1 : u0. Ports: inputs "u0", "u1" (size n each)
// and "select" (1); output "y" (size n, direct feedthrough from all three). Stateless. E.g. which
// of a learner and its teacher drives the plant (imitation learning's mixing).
class PortSwitch final : public LeafSystem {
 public:
  explicit PortSwitch(int size);

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
};

}  // namespace rcdpr::systems
