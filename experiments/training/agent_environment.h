#pragma once

#include <memory>
#include <string>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"

namespace rcdpr::experiments {

// The learning environment of `agent` (Table I), with the non-learned blocks the paper pairs it with:
//  - tau: sliders fixed at 0;
//  - end-to-end: episodes start from the initial-point optimisation of the sliders;
//  - slider: tensions by computed torque, l_s* of eq. (10) from the Ipopt priors;
//  - tension: sliders from the Ipopt priors (pi3), or from the slider policy at `slider_policy`
//    (pi4) when it is not empty.
// Every episode but tau's starts the sliders at the initial-point optimum of its first pose, and a
// prior block starts warm from there. Rewards, scales and termination come from config.learning;
// `options` choose the observation and may add a teacher beside the learned slot
// (cdpr::CdprEnvironmentSpec::teacher_block).
struct AgentEnvironmentOptions {
  cdpr::ObservationVariant observation = cdpr::ObservationVariant::kEq7;
  std::unique_ptr<systems::System> teacher;
};
cdpr::CdprEnvironment MakeAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                           const std::string& slider_policy, AgentEnvironmentOptions options = {});

}  // namespace rcdpr::experiments
