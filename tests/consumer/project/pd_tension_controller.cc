#include "pd_tension_controller.h"

using rcdpr::systems::Context;

PdTensionController::PdTensionController(const rcdpr::cdpr::CdprModel& model, double control_period_s)
    : LeafSystem("pd_tensions"),
      model_(model),
      distribution_(model),
      position_gain_(25.0, 25.0, 0.05),
      velocity_gain_(2.0, 2.0, 0.0) {
  for (const char* name : {"desired_pose", "desired_velocity", "measured_pose", "measured_velocity"}) {
    DeclareVectorInputPort(name, 3);
  }
  DeclareVectorInputPort("realized_sliders", 4);
  const int tensions = DeclareDiscreteState(Eigen::VectorXd::Constant(4, model.parameters().tension_min_n));
  DeclareVectorOutputPort(
      "tension_command", 4,
      [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0); },
      rcdpr::systems::Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(control_period_s, 0.0, tensions, &PdTensionController::Update);
}

void PdTensionController::Update(const Context& context, Eigen::Ref<Eigen::VectorXd> tensions) const {
  const Eigen::Vector3d desired_pose = GetInputPort("desired_pose").Eval(context);
  const Eigen::Vector3d desired_velocity = GetInputPort("desired_velocity").Eval(context);
  const Eigen::Vector3d pose = GetInputPort("measured_pose").Eval(context);
  const Eigen::Vector3d velocity = GetInputPort("measured_velocity").Eval(context);
  const Eigen::Vector4d sliders = GetInputPort("realized_sliders").Eval(context);
  const Eigen::Vector3d wrench =
      position_gain_.cwiseProduct(desired_pose - pose) + velocity_gain_.cwiseProduct(desired_velocity - velocity);
  tensions = distribution_.Solve(model_.CalcPullingMap(pose, sliders), wrench).tensions_n;
}
