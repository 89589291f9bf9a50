#include "optim/slider_prior_block.h"

#include <exception>

namespace rcdpr::optim {

SliderPriorBlock::Workspace::Workspace(const systems::CdprModel& model, const PriorConfig& config)
    : solver(std::make_shared<SliderPriorSolver>(model, config)) {}

SliderPriorBlock::Workspace::Workspace(const Workspace& other)
    : solver(std::make_shared<SliderPriorSolver>(*other.solver)), statistics(other.statistics) {}

SliderPriorBlock::SliderPriorBlock(const systems::CdprModel& model, const PriorConfig& config, double control_period_s)
    : LeafSystem("slider_prior") {
  DeclareVectorInputPort("desired_pose", 3);
  const int group = DeclareDiscreteState(Eigen::VectorXd::Zero(5));
  DeclareAbstractState(Workspace(model, config));
  DeclareVectorOutputPort(
      "slider_command", 4,
      [](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0).head<4>(); },
      systems::Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(control_period_s, 0.0, group, &SliderPriorBlock::Update);
}

void SliderPriorBlock::SetInitialSolution(systems::Context* context, const Eigen::Vector4d& sliders_m) const {
  ValidateContext(*context, "SliderPriorBlock::SetInitialSolution");
  Eigen::VectorXd state(5);
  state << sliders_m, 1.0;
  context->SetDiscreteState(0, state);
}

SliderPriorBlock::Statistics SliderPriorBlock::GetStatistics(const systems::Context& context) const {
  ValidateContext(context, "SliderPriorBlock::GetStatistics");
  return context.get_abstract_state<Workspace>(0).statistics;
}

void SliderPriorBlock::Update(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> state) const {
  Workspace& workspace = context.get_mutable_abstract_state<Workspace>(0);
  Step(workspace.solver.get(), get_input_port(0).Eval(context), state, &workspace.statistics);
}

void SliderPriorBlock::Step(SliderPriorSolver* solver, const Eigen::Vector3d& desired_pose,
                            Eigen::Ref<Eigen::VectorXd> state, Statistics* statistics) {
  const bool has_solution = state[4] > 0.5;
  ++statistics->solves;
  try {
    const SliderPrior prior = has_solution ? solver->SolveWarm(desired_pose, state.head<4>())
                                           : solver->SolveCold(desired_pose);
    if (prior.used_global_search) ++statistics->global_searches;
    if (!prior.sliders_m.allFinite() || (!prior.converged && has_solution)) {
      ++statistics->failures;
      return;
    }
    state.head<4>() = prior.sliders_m;
    state[4] = 1.0;
  } catch (const std::exception&) {
    ++statistics->failures;
  }
}

InitialPointOptimizer::InitialPointOptimizer(const systems::CdprModel& model, const PriorConfig& config)
    : solver_(model, config) {}

SliderPrior InitialPointOptimizer::Solve(const Eigen::Vector3d& pose) { return solver_.SolveCold(pose); }

}  // namespace rcdpr::optim
