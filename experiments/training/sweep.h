#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"
#include "experiments/parallel/process_group.h"

namespace rcdpr::experiments {

// A training of a sweep, named as its policy file in examples/policies.
struct SweepTraining {
  std::string name;
  cdpr::Agent agent;
  bool on_slider_agent;  // the tension agent on the same seed's slider agent (pi4), not the priors
};
// "tau" (A_tau), "end-to-end", "slider" (dA_ls), "tension-priors" (dA_tau on the priors, pi3),
// "tension-slider" (dA_tau on the seed's slider agent, pi4).
const std::vector<SweepTraining>& SweepTrainings();

struct SweepSpec {
  std::vector<std::string> trainings;  // of SweepTrainings()
  std::vector<std::uint64_t> seeds;
  std::string out_dir;
  std::string config_path;
  int parallel = 1;             // trainings at a time (processes)
  std::optional<int> episodes;  // every training's, instead of Table I's or the configuration's
  // The ranks of an MPI job (LaunchedProcessGroup()) instead of local processes: each rank trains
  // its share of the jobs (RanksOfJobs: a seed's slider and tension-slider together), one at a
  // time (`parallel` does not apply), and rank 0 gathers the policies once all have ended.
  const ProcessGroup* ranks = nullptr;
};

// One training of a sweep: where it trains, what it needs first.
struct SweepJob {
  SweepTraining training;
  std::uint64_t seed = 0;
  std::string directory;   // <out>/seed-<n>/<training>
  std::vector<int> after;  // jobs that must finish first (tension-slider: the seed's slider)
};

// The jobs of `spec`, seed by seed in the order of SweepTrainings(); throws std::invalid_argument
// for an unknown training, no trainings or no seeds, and when tension-slider is asked for without
// slider (which it trains on) and the tree holds no finished slider agent of that seed.
std::vector<SweepJob> PlanSweep(const SweepSpec& spec);

// Runs the sweep: every job with TrainAgent into its folder, `spec.parallel` at a time in
// processes. Resumable job by job: a job whose folder holds training.txt is done and skipped, one
// whose folder holds a checkpoint continues from it, the others start fresh; a job's progress
// lines go to its folder's train.log. `report` gets a line per job as it ends, with the sweep's
// ETA (the remaining jobs at the mean duration of finished jobs of the same training, naming the
// trainings none of whose jobs has ended; on MPI ranks, each rank's line and ETA are of its own
// jobs). At the end the best actors are gathered into <out>/policies/seed-<n>/<training>.policy
// (with <training>.txt), the layout `rcdpr compare --policies <out>/policies` compares across the
// seeds, and each training's held-out evaluations over its seeds are plotted in
// <out>/evaluations_<training>.png (PlotSweepEvaluations; with gnuplot). Returns the number of jobs
// that failed.
int RunSweep(const ExperimentConfig& config, const SweepSpec& spec,
             const std::function<void(const std::string&)>& report);

}  // namespace rcdpr::experiments
