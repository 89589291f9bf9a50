#pragma once

#include <map>

#include "cdpr/learning/cdpr_environment.h"
#include "cdpr/learning/observation.h"
#include "cdpr/learning/reward.h"
#include "experiments/config/domain_randomization.h"
#include "learning/imitation/dagger_config.h"
#include "learning/off_policy/off_policy_config.h"
#include "learning/td3/td3_config.h"
#include "systems/config/config_file.h"

namespace rcdpr::experiments {

// How one agent of Table I is trained: its reward weights, the pose term of its e_x (the
// configuration's for all agents, or its own), its TD3 hyperparameters and the training loop's
// settings (for both: Table I's values, then the configuration's overrides for all agents, then its
// own), and the same with the optional learning.fine_tuning.td3 on top, for a run that starts from a
// given actor (rcdpr train --init-policy).
struct AgentTrainingConfig {
  cdpr::RewardWeights weights;
  cdpr::PoseErrorScales pose_error;
  learning::Td3Config td3;
  learning::OffPolicyConfig loop;
  learning::Td3Config fine_tuning_td3;
  learning::OffPolicyConfig fine_tuning_loop;
};

// How students learn from a teacher (rcdpr train --teacher): DAgger's settings and the
// wrench-space loss's weight on the tension error along P's null space.
struct ImitationConfig {
  learning::DaggerConfig dagger;
  double null_weight_m_per_n = 0.01;
};

// The configuration's "learning" section.
struct LearningConfig {
  cdpr::ObservationScales scales;
  cdpr::PoseErrorScales pose_error;  // the optional section "pose_error" (absent: x and y only), for every agent
  double max_position_error_m = 0.1;
  double termination_reward_per_step = -10.0;
  // Held-out evaluation trajectories: seeds first_evaluation_seed, +1, ... (training episodes use
  // hashed seeds; `rcdpr compare` starts elsewhere, see its --seed).
  int evaluation_trajectories = 10;
  std::uint64_t first_evaluation_seed = 1000000;
  int checkpoint_every_episodes = 50;
  // The optional subsection "domain_randomization": the simulated robot drawn anew per episode
  // (training and held-out evaluation alike); empty: the configuration's robot throughout.
  DomainRandomization domain_randomization;
  std::map<cdpr::Agent, AgentTrainingConfig> agents;
  // The tension agent trains in two settings: agents[kTension] is the one on a slider policy (pi4),
  // this the one on the Ipopt priors (pi3): agents[kTension] with the "pose_error" and "td3" of the
  // optional subsection "on_priors" on top.
  AgentTrainingConfig tension_on_priors;
  // The optional subsection "imitation" (null_weight_m_per_n, "dagger": DaggerConfig overrides).
  ImitationConfig imitation;

  // The training configuration of `agent`; `on_priors` selects tension_on_priors for kTension.
  const AgentTrainingConfig& For(cdpr::Agent agent, bool on_priors) const {
    return agent == cdpr::Agent::kTension && on_priors ? tension_on_priors : agents.at(agent);
  }
};

// Reads section "learning": observation scales, the optional "pose_error" (orientation_scale_rad,
// angular_velocity_scale_rad_per_s: cdpr::PoseErrorScales, both > 0), termination, evaluation and checkpoint cadence,
// "td3" overrides for every agent (Td3Config and OffPolicyConfig field names, e.g. warmup_steps:
// 2000), and per agent
// ("tau", "end-to-end", "slider", "tension") its reward weights w1..w5, optionally its own
// "pose_error" (replacing the section's) and its own "td3" overrides, for "tension" also
// "on_priors: {pose_error: {...}, td3: {...}}" (pi3's settings over pi4's, both optional), and the
// optional "fine_tuning: {td3: {...}}" over every agent's settings for runs from a given actor.
// Errors name file, line and field.
LearningConfig ReadLearningConfig(const systems::ConfigFile& file);

}  // namespace rcdpr::experiments
