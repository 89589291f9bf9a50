#pragma once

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
// prior block starts warm from there. Rewards, scales and termination come from config.learning.
cdpr::CdprEnvironment MakeAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                           const std::string& slider_policy);

}  // namespace rcdpr::experiments
