#include "cdpr/controllers/wrench_tension_controller.h"

namespace rcdpr::cdpr {

WrenchTensionController::WrenchTensionController(const std::string& name, const CdprModel& model,
                                                 double control_period_s)
    : systems::LeafSystem(name), model_(model), distribution_(model_) {
  for (const char* port :
       {"desired_pose", "desired_velocity", "desired_acceleration", "measured_pose", "measured_velocity"}) {
    DeclareVectorInputPort(port, 3);
  }
  DeclareVectorInputPort("realized_sliders", kNumCables);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(kNumCables + 1);
  initial.head<kNumCables>().setConstant(model.parameters().tension_min_n);
  const int group = DeclareDiscreteState(initial);
  DeclareVectorOutputPort(
      "tension_command", kNumCables,
      [](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = context.get_discrete_state(0).head<kNumCables>();
      },
      systems::Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(control_period_s, 0.0, group, &WrenchTensionController::Update);
}

long WrenchTensionController::num_infeasible_steps(const systems::Context& context) const {
  ValidateContext(context, "WrenchTensionController::num_infeasible_steps");
  return static_cast<long>(context.get_discrete_state(0)[kNumCables]);
}

void WrenchTensionController::Update(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> state) const {
  const TrackingSample sample{get_input_port(0).Eval(context), get_input_port(1).Eval(context),
                              get_input_port(2).Eval(context), get_input_port(3).Eval(context),
                              get_input_port(4).Eval(context)};
  const Eigen::Vector4d sliders = get_input_port(5).Eval(context);
  const TensionSolution solution = distribution_.Solve(model_.CalcPullingMap(sample.pose, sliders), CalcWrench(sample));
  state.head<kNumCables>() = solution.tensions_n;
  if (!solution.feasible) state[kNumCables] += 1.0;
}

}  // namespace rcdpr::cdpr
