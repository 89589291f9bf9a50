#include "cdpr/learning/observation_input_block.h"

namespace rcdpr::cdpr {

ObservationInputBlock::ObservationInputBlock(std::string name, ObservationVariant variant)
    : LeafSystem(std::move(name)), variant_(variant) {
  for (const char* port : {"measured_pose", "measured_velocity", "desired_pose", "desired_velocity"}) {
    DeclareVectorInputPort(port, 3);
  }
  DeclareVectorInputPort("realized_tensions", 4);
  DeclareVectorInputPort("realized_sliders", 4);
  if (variant_ == ObservationVariant::kFeedForward) DeclareVectorInputPort("desired_acceleration", 3);
}

ObservationInputs ObservationInputBlock::ReadObservationInputs(const systems::Context& context) const {
  ObservationInputs inputs;
  inputs.measured_pose = get_input_port(0).Eval(context);
  inputs.measured_velocity = get_input_port(1).Eval(context);
  inputs.desired_pose = get_input_port(2).Eval(context);
  inputs.desired_velocity = get_input_port(3).Eval(context);
  inputs.realized_tensions = get_input_port(4).Eval(context);
  inputs.realized_sliders = get_input_port(5).Eval(context);
  if (variant_ == ObservationVariant::kFeedForward) inputs.desired_acceleration = get_input_port(6).Eval(context);
  return inputs;
}

}  // namespace rcdpr::cdpr
