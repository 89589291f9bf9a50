#include "examples/rcdpr/policy_run.h"

#include <algorithm>

#include "examples/rcdpr/gnuplot.h"
#include "examples/rcdpr/trajectory_plot.h"
#include "optim/prior_episode.h"
#include "systems/analysis/simulator.h"

namespace rcdpr::tool {

SharedReference::SharedReference(const ToolConfig& config, const diagrams::ClosedLoop& probe, std::uint64_t seed,
                                 optim::InitialPointOptimizer* initial_point)
    : config_(config), seed_(seed), initial_point_(initial_point) {
  auto context = probe.diagram().CreateDefaultContext();
  probe.PrepareEpisode(context.get(), seed, Eigen::Vector4d::Zero());
  reference_ = probe.trajectory().GetTrajectory(probe.diagram().GetSubsystemContext(probe.trajectory(), *context));
  duration_s_ = probe.GetDuration(*context);
}

const Eigen::Vector4d& SharedReference::InitialSliders() {
  if (!initial_sliders_) initial_sliders_ = initial_point_->Solve(reference_->Evaluate(0.0).pose).sliders_m;
  return *initial_sliders_;
}

const optim::SliderPriorSchedule& SharedReference::Priors() {
  if (!priors_) {
    priors_ = optim::ComputeSliderPriorSchedule(systems::CdprModel(config_.cdpr.robot), config_.prior, *reference_,
                                                config_.cdpr.simulation.control_period_s, duration_s_,
                                                InitialSliders());
  }
  return *priors_;
}

PolicyRun RunPolicy(const std::string& policy, const PolicyDefinition& definition, const ToolConfig& config,
                    const TrainedPolicies& policies, SharedReference* reference, const std::string& log_csv) {
  const Eigen::Vector4d initial =
      definition.starts_from_initial_point ? reference->InitialSliders() : Eigen::Vector4d::Zero();
  const optim::SliderPriorSchedule* priors = definition.runs_on_priors ? &reference->Priors() : nullptr;
  const diagrams::ClosedLoop loop(config.cdpr, MakePolicyBlocks(policy, config, policies, priors));
  systems::Simulator simulator(loop.diagram(), nullptr, config.cdpr.simulation.integrator);
  simulator.set_measure_update_time(true);
  systems::Context& context = simulator.get_mutable_context();
  optim::PrepareEpisode(loop, &context, reference->seed(), initial);
  simulator.AdvanceTo(reference->duration_s());
  PolicyRun run;
  const systems::VectorLog& log = loop.GetLog(context);
  run.metrics = diagrams::CalcEpisodeMetrics(log);
  double cpu_s = priors != nullptr ? priors->solve_cpu_s : 0.0;
  long steps = 0;
  for (const auto& timing : simulator.GetUpdateTimings()) {
    if (timing.system != loop.slider_block() && timing.system != loop.tension_block()) continue;
    cpu_s += timing.cpu_time_s;
    steps = std::max(steps, timing.calls);
  }
  run.compute_us_per_step = steps > 0 ? 1e6 * cpu_s / steps : 0.0;
  if (!log_csv.empty()) {
    WriteClosedLoopLog(log_csv, log);
    if (GnuplotAvailable()) {
      const std::string png = log_csv.substr(0, log_csv.size() - 4) + ".png";
      PlotTrajectory(log_csv, png, loop.model(), log, "rcdpr compare: " + policy + " " + definition.description);
    }
  }
  return run;
}

}  // namespace rcdpr::tool
