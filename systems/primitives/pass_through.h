#pragma once

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Copies its input to its output: y = u. Ports: input "u" (size n), output "y" (size n, direct
// feedthrough). Stateless. Useful to rename or fan out a signal, and as the benchmark load.
class PassThrough final : public LeafSystem {
 public:
  explicit PassThrough(int size);

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
};

}  // namespace rcdpr::systems
