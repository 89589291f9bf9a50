#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/controller_run.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/parallel/process_group.h"

namespace rcdpr::experiments {

// What a comparison runs: the controllers (by registry name, in table order) on the same seeded
// references first_seed, first_seed + 1, ...
struct ComparisonSpec {
  std::vector<std::string> controllers;
  std::string policies_dir;  // the trained actors the controllers declare
  long references = 100;
  std::uint64_t first_seed = 2000000;
  int workers = 0;  // worker processes; 0: one per core
  // The ranks of an MPI job (LaunchedProcessGroup()), each one worker, instead of worker processes;
  // the result is complete on rank 0 only.
  const ProcessGroup* ranks = nullptr;
  // The first reference's closed-loop logs, trajectory_<controller>.csv (and .png with gnuplot),
  // go to this folder; empty: none.
  std::string trajectory_dir;
  std::string figure_title_prefix = "rcdpr compare";  // "<prefix>: <controller> <description>"
};

// Every run of a comparison.
struct ComparisonResult {
  std::string policy_set;  // the label of the trained actors (PolicySet), e.g. "seed-0"
  std::vector<std::string> controllers;
  std::vector<std::string> descriptions;
  std::vector<std::uint64_t> seeds;              // of the references
  std::vector<std::vector<ControllerRun>> runs;  // [controller][reference]
  int workers = 0;
  bool on_ranks = false;  // the workers were the ranks of an MPI job
  double wall_time_s = 0.0;
};

// Runs every controller on every reference. Worker process w takes references w, w + workers, ...
// and runs all controllers on each (each run in its own Context; Debian's sequential MUMPS, Ipopt's
// linear solver, is not thread-safe, so Ipopt solves run in parallel only in separate processes):
// the results do not depend on the number of workers (or ranks: spec.ranks). Controllers that declare the slider priors
// share one solve per reference, each charged its CPU time; the trained actors are loaded once,
// before the workers start. Throws std::invalid_argument for an unknown controller or a bad count
// (UsageError-worthy input is the caller's to check), std::runtime_error naming the controller and
// the reference when a run fails.
ComparisonResult RunComparison(const ControllerRegistry& registry, const ExperimentConfig& config,
                               const ComparisonSpec& spec);

// RunComparison on each set of trained actors (e.g. one per training seed, FindPolicySets) instead
// of spec.policies_dir, on the same references; the first reference's logs come from the first set.
std::vector<ComparisonResult> RunComparisons(const ControllerRegistry& registry, const ExperimentConfig& config,
                                             const ComparisonSpec& spec, const std::vector<PolicySet>& sets);

}  // namespace rcdpr::experiments
