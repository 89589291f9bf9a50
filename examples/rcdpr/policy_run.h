#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "diagrams/closed_loop.h"
#include "diagrams/episode_metrics.h"
#include "examples/rcdpr/policy_set.h"
#include "examples/rcdpr/tool_config.h"
#include "optim/slider_prior_block.h"
#include "optim/slider_prior_schedule.h"
#include "systems/cdpr/bezier_trajectory.h"

namespace rcdpr::tool {

// The per-reference results of one policy.
struct PolicyRun {
  diagrams::EpisodeMetrics metrics;
  double compute_us_per_step = 0.0;  // CPU time of the controller blocks per control step
};

// One reference as every policy sees it: its seeded trajectory and duration, the initial-point
// sliders (the cold prior at the start pose) and the Ipopt priors along it, each computed on first
// use. pi0 and pi3 share the priors: they depend on the desired poses only, so both policies would
// solve the same problems, and played back by a SequenceSource they give the online
// SliderPriorBlock's simulation exactly (optim_test pins this).
class SharedReference {
 public:
  // `probe`: any closed loop of `config` (it draws the reference for the seed).
  SharedReference(const ToolConfig& config, const diagrams::ClosedLoop& probe, std::uint64_t seed,
                  optim::InitialPointOptimizer* initial_point);

  std::uint64_t seed() const { return seed_; }
  double duration_s() const { return duration_s_; }
  const Eigen::Vector4d& InitialSliders();
  // The priors along the reference from the initial-point sliders.
  const optim::SliderPriorSchedule& Priors();

 private:
  const ToolConfig& config_;
  std::uint64_t seed_;
  optim::InitialPointOptimizer* initial_point_;
  std::optional<systems::BezierTrajectory> reference_;
  double duration_s_ = 0.0;
  std::optional<Eigen::Vector4d> initial_sliders_;
  std::optional<optim::SliderPriorSchedule> priors_;
};

// Runs one policy (pi0 ... pi4) on `reference`; writes the log and its figure to `log_csv` unless empty.
PolicyRun RunPolicy(const std::string& policy, const PolicyDefinition& definition, const ToolConfig& config,
                    const TrainedPolicies& policies, SharedReference* reference, const std::string& log_csv);

}  // namespace rcdpr::tool
