#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/config/cdpr_config.h"
#include "cdpr/learning/observation.h"
#include "cdpr/learning/policy_block.h"
#include "cdpr/learning/reward.h"
#include "learning/environments/diagram_env.h"
#include "systems/math/exact_sum.h"

namespace rcdpr::cdpr {

// The four agents of Table I.
enum class Agent {
  kTau,       // A_tau: tensions only, sliders fixed at 0, eq. (9)
  kEndToEnd,  // A_{ls,tau}: sliders then tensions (a_t of eq. 6), eq. (8)
  kSlider,    // dA_ls: sliders, imitating the priors, eq. (10); tensions from a given controller
  kTension,   // dA_tau: tensions, eq. (11); sliders from a given block (priors or a slider policy)
};

// "tau", "end-to-end", "slider", "tension"; throws std::invalid_argument otherwise.
Agent ParseAgent(const std::string& name);
std::string AgentName(Agent agent);
RewardKind RewardOf(Agent agent);
// The actions of `agent` (a_t of eq. (6) is sliders, then tensions): 4, or 8 for kEndToEnd ...
int ActionSizeOf(Agent agent);
// ... and the PolicyBlock outputs that carry them to the closed loop's commands: "slider_command"
// (entries 0-3 of kEndToEnd and kSlider) and "tension_command" (entries 4-7 of kEndToEnd, 0-3 of
// kTau and kTension).
std::vector<PolicyBlock::ActionOutput> ActionOutputsOf(Agent agent);

// What an rCDPR learning environment is made of, beyond the robot's configuration.
struct CdprEnvironmentSpec {
  Agent agent = Agent::kTau;
  RewardWeights weights;
  ObservationScales scales;
  PoseErrorScales pose_error;         // the orientation's part of the rewards' e_x (0: x and y only)
  double max_position_error_m = 0.1;  // a larger tracking error terminates the episode
  // A terminated episode also receives this reward for every step its reference had left: the
  // rewards are costs, and without it ending an episode early would be the best policy.
  double termination_reward_per_step = -10.0;
  bool measurement_noise = true;
  ObservationVariant observation = ObservationVariant::kEq7;
  // The non-learned blocks: for kTension the slider block (priors or a slider policy); for kSlider
  // the tension block and the source of l_s* for eq. (10) (input "desired_pose", one 4-vector output).
  std::unique_ptr<systems::System> slider_block;
  std::unique_ptr<systems::System> tension_block;
  std::unique_ptr<systems::System> prior_block;
  // The sliders an episode starts from given its first desired pose (the initial-point
  // optimisation); unset: all at 0.
  std::function<Eigen::Vector4d(const Eigen::Vector3d& start_pose)> initial_sliders;
  // Called at every reset once the episode is set up, e.g. to start a prior block from the initial
  // sliders.
  std::function<void(const diagrams::Diagram& environment, systems::Context* root, const Eigen::Vector4d& sliders)>
      on_reset;
  // Optional, for imitation learning (agents other than end-to-end): a block with the learned slot's
  // ports (its inputs connected by name to the closed loop, its first output the slot's 4 commands),
  // run beside the learner. The environment then has a second input "use_teacher" (1; sampled with
  // the action at each control instant): above 0.5 the teacher's command drives the slot for that
  // step instead of the action. Its output "teacher_action" is the teacher's command for the state
  // the last step started from (what it held during the step), the label of that observation.
  std::unique_ptr<systems::System> teacher_block;
};

// How closely the current (or last) episode tracked: the true position and orientation errors
// after every step.
struct EpisodeTracking {
  double squared_error_sum_m2 = 0.0;  // this episode
  double squared_orientation_error_sum_rad2 = 0.0;
  int steps = 0;
  int reference_steps = 0;  // control periods the episode's reference lasts (the truncation)
  // Every episode of the environment, as exact sums: a window's statistic (a held-out evaluation's
  // RMSE, the difference of two readings) does not depend on the episodes before it.
  systems::ExactSum lifetime_squared_error_sum_m2;
  systems::ExactSum lifetime_squared_orientation_error_sum_rad2;
  long lifetime_steps = 0;
  double RmseMm() const { return steps > 0 ? 1e3 * std::sqrt(squared_error_sum_m2 / steps) : 0.0; }
};

// An rCDPR learning environment and its episode statistics.
struct CdprEnvironment {
  std::unique_ptr<learning::DiagramEnv> env;
  std::shared_ptr<const EpisodeTracking> tracking;
};

// The closed loop (ClosedLoop) with the agent's slot fed by the input "action" (through a hold
// sampled at each control instant, as a PolicyBlock's output is), the eq. (7) observation and the
// agent's reward. One step is one control period; the episode is truncated when the reference ends
// and terminated when the position error exceeds spec.max_position_error_m, the platform's centre
// leaves the frame or the pose is not finite. Action bounds: the rail travel for sliders,
// [tension_min, tension_max] for tensions.
CdprEnvironment MakeCdprEnvironment(const CdprConfig& config, CdprEnvironmentSpec spec);

}  // namespace rcdpr::cdpr
