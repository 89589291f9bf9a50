#include "systems/controllers/computed_torque_controller.h"

namespace rcdpr::systems {

ComputedTorqueController::ComputedTorqueController(const CdprModel& model, const ComputedTorqueGains& gains,
                                                   double control_period_s)
    : LeafSystem("computed_torque"), model_(model), distribution_(model_), gains_(gains) {
  for (const char* name : {"desired_pose", "desired_velocity", "desired_acceleration", "measured_pose", "measured_velocity"}) {
    DeclareVectorInputPort(name, 3);
  }
  DeclareVectorInputPort("realized_sliders", kNumCables);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(kNumCables + 1);
  initial.head<kNumCables>().setConstant(model.parameters().tension_min_n);
  const int group = DeclareDiscreteState(initial);
  DeclareVectorOutputPort(
      "tension_command", kNumCables,
      [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0).head<kNumCables>(); },
      Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(control_period_s, 0.0, group, &ComputedTorqueController::Update);
}

long ComputedTorqueController::num_infeasible_steps(const Context& context) const {
  ValidateContext(context, "ComputedTorqueController::num_infeasible_steps");
  return static_cast<long>(context.get_discrete_state(0)[kNumCables]);
}

void ComputedTorqueController::Update(const Context& context, Eigen::Ref<Eigen::VectorXd> state) const {
  const Eigen::Vector3d desired_pose = get_input_port(0).Eval(context);
  const Eigen::Vector3d desired_velocity = get_input_port(1).Eval(context);
  const Eigen::Vector3d desired_acceleration = get_input_port(2).Eval(context);
  const Eigen::Vector3d pose = get_input_port(3).Eval(context);
  const Eigen::Vector3d velocity = get_input_port(4).Eval(context);
  const Eigen::Vector4d sliders = get_input_port(5).Eval(context);
  const Eigen::Vector3d acceleration = desired_acceleration +
                                       gains_.position_gain_per_s2.cwiseProduct(desired_pose - pose) +
                                       gains_.velocity_gain_per_s.cwiseProduct(desired_velocity - velocity);
  const Eigen::Vector3d wrench = model_.mass_matrix() * acceleration + model_.damping_matrix() * velocity;
  const TensionSolution solution = distribution_.Solve(model_.CalcPullingMap(pose, sliders), wrench);
  state.head<kNumCables>() = solution.tensions_n;
  if (!solution.feasible) state[kNumCables] += 1.0;
}

}  // namespace rcdpr::systems
