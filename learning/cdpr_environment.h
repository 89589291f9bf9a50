#pragma once

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "diagrams/closed_loop.h"
#include "learning/diagram_env.h"
#include "learning/observation.h"
#include "learning/reward.h"
#include "systems/cdpr/cdpr_config.h"

namespace rcdpr::learning {

// The four agents of Table I.
enum class Agent {
  kTau,        // A_tau: tensions only, sliders fixed at 0, eq. (9)
  kEndToEnd,   // A_{ls,tau}: sliders then tensions (a_t of eq. 6), eq. (8)
  kSlider,     // dA_ls: sliders, imitating the priors, eq. (10); tensions from a given controller
  kTension,    // dA_tau: tensions, eq. (11); sliders from a given block (priors or a slider policy)
};

// "tau", "end-to-end", "slider", "tension"; throws std::invalid_argument otherwise.
Agent ParseAgent(const std::string& name);
std::string AgentName(Agent agent);
RewardKind RewardOf(Agent agent);

// What an rCDPR learning environment is made of, beyond the robot's configuration.
struct CdprEnvironmentSpec {
  Agent agent = Agent::kTau;
  RewardWeights weights;
  ObservationScales scales;
  double max_position_error_m = 0.1;  // a larger tracking error terminates the episode
  bool measurement_noise = true;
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
};

// The closed loop of DESIGN.md section 6 with the agent's slot fed by the input "action" (through a
// hold sampled at each control instant, as a PolicyBlock's output is), the eq. (7) observation and
// the agent's reward. One step is one control period; the episode is
// truncated when the reference ends and terminated when the position error exceeds
// spec.max_position_error_m or the platform leaves the frame. Action bounds: the rail travel for
// sliders, [tension_min, tension_max] for tensions.
std::unique_ptr<DiagramEnv> MakeCdprEnvironment(const systems::CdprConfig& config, CdprEnvironmentSpec spec);

}  // namespace rcdpr::learning
