#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// A constant signal. Ports: output "y" (size of the value). The value is numeric parameter 0, so
// each Context may set its own (Context::SetNumericParameter(0, value)).
class ConstantVectorSource final : public LeafSystem {
 public:
  explicit ConstantVectorSource(const Eigen::VectorXd& value);

 private:
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
};

}  // namespace rcdpr::systems
