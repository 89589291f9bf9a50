#include "systems/primitives/pass_through.h"

namespace rcdpr::systems {

PassThrough::PassThrough(int size) : LeafSystem("pass_through") {
  DeclareVectorInputPort("u", size);
  DeclareVectorOutputPort("y", size, &PassThrough::CalcOutput, Prerequisites::Input(0));
}

void PassThrough::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = get_input_port(0).Eval(context);
}

}  // namespace rcdpr::systems
