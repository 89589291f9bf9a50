#include "experiments/controllers/controller_run.h"

#include <algorithm>
#include <stdexcept>

#include "experiments/controllers/controller_resources.h"
#include "experiments/reporting/closed_loop_log.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/trajectory_figure.h"
#include "optim/prior_episode.h"

namespace rcdpr::experiments {

const std::vector<RunColumn>& RunColumns() {
  static const std::vector<RunColumn> columns = [] {
    std::vector<RunColumn> list;
    for (const cdpr::EpisodeMetricInfo& metric : cdpr::EpisodeMetricList()) {
      if (*metric.heading == '\0') continue;
      const auto member = metric.member;
      list.push_back({metric.name, metric.heading, [member](const ControllerRun& run) { return run.metrics.*member; }});
    }
    list.push_back(
        {"compute_us_per_step", "CPU us/step", [](const ControllerRun& run) { return run.compute_us_per_step; }});
    return list;
  }();
  return columns;
}

std::size_t RunColumnIndex(const std::string& name) {
  const auto& columns = RunColumns();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == name) return c;
  }
  throw std::invalid_argument("RunColumnIndex: no comparison column '" + name + "'");
}

ControllerSimulation::ControllerSimulation(const ControllerDefinition& controller, const ExperimentConfig& config,
                                           const TrainedActors& actors, SharedReference* reference,
                                           const ControllerSimulationOptions& options)
    : reference_(reference) {
  const bool shared = options.play_back_shared_priors && controller.needs.slider_priors;
  const ControllerResources resources(config, controller, actors, shared ? &reference->Priors() : nullptr);
  cdpr::ControllerBlocks blocks = controller.make_blocks(resources);
  const bool has_slots = blocks.combined != nullptr || (blocks.slider != nullptr && blocks.tension != nullptr);
  if (!has_slots) {
    throw std::invalid_argument("controller '" + controller.name + "' leaves the " +
                                (blocks.slider == nullptr ? "slider" : "tension") +
                                " slot empty (its factory must return a slider and a tension block, or one "
                                "combined block)");
  }
  if (resources.played_back_priors()) charged_cpu_s_ = reference->Priors().solve_cpu_s;
  cdpr::ClosedLoopOptions loop_options;
  loop_options.measurement_noise = options.measurement_noise;
  loop_ = std::make_unique<cdpr::ClosedLoop>(config.cdpr, std::move(blocks), loop_options);
  simulator_ = std::make_unique<systems::Simulator>(loop_->diagram(), nullptr, config.cdpr.simulation.integrator);
  simulator_->set_measure_update_time(true);
  if (controller.needs.slider_start == SliderStart::kInitialPoint) initial_sliders_ = reference->InitialSliders();
  optim::PrepareEpisode(*loop_, &simulator_->get_mutable_context(), reference->seed(), initial_sliders_);
}

void ControllerSimulation::Run() { simulator_->AdvanceTo(reference_->duration_s()); }

ControllerRun ControllerSimulation::Result() const {
  ControllerRun run;
  run.metrics = cdpr::CalcEpisodeMetrics(log());
  double cpu_s = charged_cpu_s_;
  long steps = 0;
  for (const auto& timing : simulator_->GetUpdateTimings()) {
    if (timing.system != loop_->slider_block() && timing.system != loop_->tension_block()) continue;
    cpu_s += timing.cpu_time_s;
    steps = std::max(steps, timing.calls);
  }
  run.compute_us_per_step = steps > 0 ? 1e6 * cpu_s / steps : 0.0;
  return run;
}

ControllerRun RunController(const ControllerDefinition& controller, const ExperimentConfig& config,
                            const TrainedActors& actors, SharedReference* reference, const std::string& log_csv,
                            const std::string& figure_title) {
  ControllerSimulation simulation(controller, config, actors, reference);
  simulation.Run();
  if (!log_csv.empty()) {
    WriteClosedLoopLog(log_csv, simulation.log());
    if (GnuplotAvailable()) {
      const std::string png = log_csv.substr(0, log_csv.rfind('.')) + ".png";
      PlotTrajectory(log_csv, png, simulation.loop().model(), simulation.log(), figure_title);
    }
  }
  return simulation.Result();
}

}  // namespace rcdpr::experiments
