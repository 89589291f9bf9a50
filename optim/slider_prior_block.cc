#include "optim/slider_prior_block.h"

#include <exception>

namespace rcdpr::optim {

SliderPriorBlock::Workspace::Workspace(const cdpr::CdprModel& model, const PriorConfig& config)
    : solver(std::make_shared<SliderPriorSolver>(model, config)) {}

SliderPriorBlock::Workspace::Workspace(const Workspace& other)
    : solver(std::make_shared<SliderPriorSolver>(*other.solver)), statistics(other.statistics) {}

SliderPriorBlock::SliderPriorBlock(const cdpr::CdprModel& model, const PriorConfig& config, double control_period_s)
    : LeafSystem("slider_prior") {
  DeclareVectorInputPort("desired_pose", 3);
  const int hold = DeclareAbstractState(SliderHold());
  DeclareScratch(Workspace(model, config));
  DeclareVectorOutputPort(
      "slider_command", 4,
      [](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = context.get_abstract_state<SliderHold>(0).sliders_m;
      },
      systems::Prerequisites::AbstractState());
  DeclarePeriodicAbstractUpdate<SliderHold>(
      control_period_s, 0.0, hold,
      [this](const systems::Context& context, SliderHold* next) { Update(context, next); });
}

void SliderPriorBlock::SetInitialSolution(systems::Context* context, const Eigen::Vector4d& sliders_m) const {
  ValidateContext(*context, "SliderPriorBlock::SetInitialSolution");
  context->get_mutable_abstract_state<SliderHold>(0) = SliderHold{sliders_m, true};
}

SliderPriorBlock::SliderHold SliderPriorBlock::GetHold(const systems::Context& context) const {
  ValidateContext(context, "SliderPriorBlock::GetHold");
  return context.get_abstract_state<SliderHold>(0);
}

SliderPriorBlock::Statistics SliderPriorBlock::GetStatistics(const systems::Context& context) const {
  ValidateContext(context, "SliderPriorBlock::GetStatistics");
  return context.get_scratch<Workspace>(0).statistics;
}

void SliderPriorBlock::Update(const systems::Context& context, SliderHold* hold) const {
  Workspace& workspace = context.get_mutable_scratch<Workspace>(0);
  Step(workspace.solver.get(), get_input_port(0).Eval(context), hold, &workspace.statistics);
}

void SliderPriorBlock::Step(SliderPriorSolver* solver, const Eigen::Vector3d& desired_pose, SliderHold* hold,
                            Statistics* statistics) {
  ++statistics->solves;
  try {
    const SliderPrior prior =
        hold->has_solution ? solver->SolveWarm(desired_pose, hold->sliders_m) : solver->SolveCold(desired_pose);
    if (prior.used_global_search) ++statistics->global_searches;
    if (!prior.sliders_m.allFinite() || (!prior.converged && hold->has_solution)) {
      ++statistics->failures;
      return;
    }
    hold->sliders_m = prior.sliders_m;
    hold->has_solution = true;
  } catch (const std::exception&) {
    ++statistics->failures;
  }
}

InitialPointOptimizer::InitialPointOptimizer(const cdpr::CdprModel& model, const PriorConfig& config)
    : solver_(model, config) {}

SliderPrior InitialPointOptimizer::Solve(const Eigen::Vector3d& pose) { return solver_.SolveCold(pose); }

}  // namespace rcdpr::optim
