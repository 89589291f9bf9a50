#include "systems/primitives/constant_vector_source.h"

namespace rcdpr::systems {

ConstantVectorSource::ConstantVectorSource(const Eigen::VectorXd& value) : LeafSystem("constant") {
  DeclareNumericParameter(value);
  DeclareVectorOutputPort("y", static_cast<int>(value.size()), &ConstantVectorSource::CalcOutput,
                          Prerequisites::Parameters());
}

void ConstantVectorSource::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = context.get_numeric_parameter(0);
}

}  // namespace rcdpr::systems
