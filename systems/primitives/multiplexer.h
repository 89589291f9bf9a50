#pragma once

#include <vector>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Stacks its inputs into one vector. Ports: inputs "u0".."u{m-1}" (the given sizes), output "y"
// (their total size, direct feedthrough from every input). Stateless.
class Multiplexer final : public LeafSystem {
 public:
  explicit Multiplexer(const std::vector<int>& input_sizes);

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
};

}  // namespace rcdpr::systems
