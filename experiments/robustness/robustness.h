#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/controller_run.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/parallel/process_group.h"
#include "experiments/robustness/robustness_study.h"

namespace rcdpr::experiments {

// What a robustness study runs: the controllers (by registry name) on the same seeded references
// at every level of every axis of `study`.
struct RobustnessSpec {
  std::vector<std::string> controllers;
  RobustnessStudy study;
  long references = 20;
  std::uint64_t first_seed = 3000000;   // apart from compare's (2000000) and training's evaluation (1000000)
  int workers = 0;                      // worker processes; 0: one per core
  const ProcessGroup* ranks = nullptr;  // an MPI job's ranks instead (the result on rank 0 only)
};

// How a run ended: it completed; it completed with a position error above the configuration's
// learning.max_position_error_m (where training ends an episode: the controller lost the
// reference); or the simulation failed (the integrator gave up, or a value was not finite).
enum class RunOutcome : std::int32_t { kCompleted, kDiverged, kFailed };
const char* RunOutcomeName(RunOutcome outcome);  // "completed", "diverged", "failed"

struct StudyRun {
  ControllerRun run;  // zero when the run failed
  RunOutcome outcome = RunOutcome::kCompleted;
};

// Whether a controller's tensions come from a trained actor (one of the agents with tension
// outputs: tau, end-to-end, tension): what the verdicts call learned. Computed torque on the slider
// agent's sliders is model-based by this reading: its tensions come from the model.
bool HasLearnedTensions(const ControllerDefinition& controller);

// Every run of a study. Controllers that run trained actors run once per set of them (training
// seed); the others once, their runs standing for every set.
struct RobustnessResult {
  RobustnessStudy study;
  std::vector<std::string> controllers;
  std::vector<std::string> descriptions;
  std::vector<bool> learned;  // HasLearnedTensions
  std::vector<bool> per_set;  // runs trained actors
  std::vector<std::string> set_labels;
  std::vector<std::uint64_t> seeds;  // of the references
  double divergence_mm = 0.0;
  int workers = 0;
  bool on_ranks = false;
  double wall_time_s = 0.0;

  // The run of `controller` (with the actors of `set`, or its one run when it runs none) at level
  // `level` of axis `axis` on reference `reference`.
  const StudyRun& At(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set,
                     std::size_t reference) const;
  StudyRun& At(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set, std::size_t reference);
  std::size_t SetsOf(std::size_t controller) const { return per_set[controller] ? set_labels.size() : 1; }
  // Sizes runs for the axes, controllers, sets and references above (all runs completed, zero).
  void Allocate();

 private:
  std::size_t Index(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set,
                    std::size_t reference) const;
  std::vector<std::size_t> first_level_;  // of each axis, in the flat list of levels
  std::vector<StudyRun> runs_;            // [level of all axes][controller][set][reference]
};

// Runs every controller on every reference at every level of every axis, with the actors of each
// set in `sets` (FindPolicySets). Worker w takes references w, w + workers, ... and runs everything
// on each, sharing one reference and one prior solve (the priors depend on the nominal robot and
// the reference only) over levels, controllers and sets: the result does not depend on the number
// of workers or ranks. A run that fails is counted as such (its message printed to stderr), never
// ends the study. Throws std::invalid_argument for an unknown controller or a bad count, and for a
// level whose robot is invalid for a reference (ConfigAtLevel).
RobustnessResult RunRobustness(const ControllerRegistry& registry, const ExperimentConfig& config,
                               const RobustnessSpec& spec, const std::vector<PolicySet>& sets);

}  // namespace rcdpr::experiments
