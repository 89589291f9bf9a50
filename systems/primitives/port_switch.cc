#include "systems/primitives/port_switch.h"

namespace rcdpr::systems {

PortSwitch::PortSwitch(int size) : LeafSystem("port_switch") {
  DeclareVectorInputPort("u0", size);
  DeclareVectorInputPort("u1", size);
  DeclareVectorInputPort("select", 1);
  DeclareVectorOutputPort("y", size, &PortSwitch::CalcOutput, Prerequisites::AllInputs());
}

void PortSwitch::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = get_input_port(get_input_port(2).Eval(context)[0] > 0.5 ? 1 : 0).Eval(context);
}

}  // namespace rcdpr::systems
