#include "systems/primitives/gain.h"

namespace rcdpr::systems {

Gain::Gain(double k, int size) : Gain(Eigen::VectorXd::Constant(size, k)) {}

Gain::Gain(const Eigen::VectorXd& k) : LeafSystem("gain"), k_(k) {
  DeclareVectorInputPort("u", static_cast<int>(k.size()));
  DeclareVectorOutputPort("y", static_cast<int>(k.size()), &Gain::CalcOutput, Prerequisites::Input(0));
}

void Gain::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = k_.cwiseProduct(get_input_port(0).Eval(context));
}

}  // namespace rcdpr::systems
