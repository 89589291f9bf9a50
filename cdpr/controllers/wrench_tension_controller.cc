#include "cdpr/controllers/wrench_tension_controller.h"

#include <stdexcept>
#include <string>

namespace rcdpr::cdpr {

namespace {

// Discrete group 0: the tensions, the infeasible-step count, then the law's memory.
constexpr int kCountEntry = kNumCables;

}  // namespace

WrenchTensionController::WrenchTensionController(const std::string& name, const CdprModel& model,
                                                 double control_period_s, int law_state_size)
    : systems::LeafSystem(name), model_(model), distribution_(model_), law_state_size_(law_state_size) {
  if (law_state_size < 0 || law_state_size > kMaxLawStateSize) {
    throw std::invalid_argument("WrenchTensionController: system '" + name + "': the law's state size must be in [0, " +
                                std::to_string(kMaxLawStateSize) + "], got " + std::to_string(law_state_size));
  }
  for (const char* port :
       {"desired_pose", "desired_velocity", "desired_acceleration", "measured_pose", "measured_velocity"}) {
    DeclareVectorInputPort(port, 3);
  }
  DeclareVectorInputPort("realized_sliders", kNumCables);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(kNumCables + 1 + law_state_size);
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
  return static_cast<long>(context.get_discrete_state(0)[kCountEntry]);
}

Eigen::Vector3d WrenchTensionController::CalcWrench(const TrackingSample&) const {
  throw std::logic_error("WrenchTensionController: system '" + get_name() +
                         "' overrides neither CalcWrench(sample) nor CalcWrench(sample, law_state, next_law_state)");
}

Eigen::Vector3d WrenchTensionController::CalcWrench(const TrackingSample& sample,
                                                    const Eigen::Ref<const Eigen::VectorXd>&,
                                                    Eigen::Ref<Eigen::VectorXd>) const {
  return CalcWrench(sample);
}

void WrenchTensionController::Update(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> state) const {
  const TrackingSample sample{get_input_port(0).Eval(context), get_input_port(1).Eval(context),
                              get_input_port(2).Eval(context), get_input_port(3).Eval(context),
                              get_input_port(4).Eval(context)};
  const Eigen::Vector4d sliders = get_input_port(5).Eval(context);
  if (law_state_size_ == 0) {
    const TensionSolution solution =
        distribution_.Solve(model_.CalcPullingMap(sample.pose, sliders), CalcWrench(sample));
    state.head<kNumCables>() = solution.tensions_n;
    if (!solution.feasible) state[kCountEntry] += 1.0;
    return;
  }
  // Fixed capacity: no allocation at the control rate.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLawStateSize, 1> next(law_state_size_);
  const Eigen::Vector3d wrench = CalcWrench(sample, state.tail(law_state_size_), next);
  const TensionSolution solution = distribution_.Solve(model_.CalcPullingMap(sample.pose, sliders), wrench);
  state.head<kNumCables>() = solution.tensions_n;
  if (solution.feasible) {
    state.tail(law_state_size_) = next;
  } else {
    state[kCountEntry] += 1.0;
  }
}

}  // namespace rcdpr::cdpr
