#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/shared_reference.h"
#include "experiments/controllers/trained_actors.h"
#include "systems/analysis/simulator.h"

namespace rcdpr::experiments {

// What one controller achieved on one reference.
struct ControllerRun {
  cdpr::EpisodeMetrics metrics;
  double compute_us_per_step = 0.0;  // CPU time of the controller blocks per control step
};

// The columns of a comparison, derived from cdpr::EpisodeMetricList (those with a heading) and
// the compute time: (CSV column, table heading, value of a run).
struct RunColumn {
  std::string name;
  std::string heading;
  std::function<double(const ControllerRun& run)> value;
};
const std::vector<RunColumn>& RunColumns();
// The position of the column named `name` in RunColumns(); throws std::invalid_argument otherwise.
std::size_t RunColumnIndex(const std::string& name);

struct ControllerSimulationOptions {
  bool measurement_noise = true;
  // Play back the reference's shared prior solve to controllers that declare the priors (a
  // comparison); false: they solve the priors online with an optim::SliderPriorBlock, as in one
  // simulation (the same result either way).
  bool play_back_shared_priors = true;
};

// One controller on one reference: its closed loop (the controller's blocks in the slots of
// cdpr::ClosedLoop), a Simulator with the configuration's integrator timing the controller
// blocks' updates, the episode prepared (the reference's seed, the sliders where the controller
// declares they start, a prior block started warm from there).
class ControllerSimulation {
 public:
  // Throws std::invalid_argument when the controller leaves a slot empty.
  ControllerSimulation(const ControllerDefinition& controller, const ExperimentConfig& config,
                       const TrainedActors& actors, SharedReference* reference,
                       const ControllerSimulationOptions& options = {});

  // Simulates to the end of the reference.
  void Run();
  ControllerRun Result() const;

  const cdpr::ClosedLoop& loop() const { return *loop_; }
  systems::Simulator& simulator() { return *simulator_; }
  const systems::Context& context() const { return simulator_->get_context(); }
  const systems::VectorLog& log() const { return loop_->GetLog(context()); }
  const Eigen::Vector4d& initial_sliders() const { return initial_sliders_; }

 private:
  SharedReference* reference_;
  std::unique_ptr<cdpr::ClosedLoop> loop_;
  std::unique_ptr<systems::Simulator> simulator_;
  Eigen::Vector4d initial_sliders_ = Eigen::Vector4d::Zero();
  double charged_cpu_s_ = 0.0;  // the shared prior solve, when played back
};

// Runs `controller` on `reference`; writes its closed-loop log to `log_csv` and the trajectory
// figure beside it (same name, .png, when gnuplot is there, titled `figure_title`) unless `log_csv`
// is empty.
ControllerRun RunController(const ControllerDefinition& controller, const ExperimentConfig& config,
                            const TrainedActors& actors, SharedReference* reference, const std::string& log_csv = "",
                            const std::string& figure_title = "");

}  // namespace rcdpr::experiments
