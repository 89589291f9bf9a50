#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Element-wise gain: y = k .* u. Ports: input "u" (size n), output "y" (size n, direct
// feedthrough). Stateless.
class Gain final : public LeafSystem {
 public:
  // The same gain on every element.
  Gain(double k, int size);
  // One gain per element.
  explicit Gain(const Eigen::VectorXd& k);

  const Eigen::VectorXd& k() const { return k_; }

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;

  Eigen::VectorXd k_;
};

}  // namespace rcdpr::systems
