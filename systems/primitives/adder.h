#pragma once

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Sums its inputs: sum = u0 + u1 + ... Ports: inputs "u0".."u{m-1}" (size n each), output "sum"
// (size n, direct feedthrough from every input). Stateless.
class Adder final : public LeafSystem {
 public:
  Adder(int num_inputs, int size);

 private:
  void CalcSum(const Context& context, Eigen::Ref<Eigen::VectorXd> sum) const;
};

}  // namespace rcdpr::systems
