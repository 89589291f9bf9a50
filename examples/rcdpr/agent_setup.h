#pragma once

#include <string>

#include "examples/rcdpr/tool_config.h"
#include "learning/cdpr_environment.h"
#include "learning/policy_block.h"

namespace rcdpr::tool {

// The controller-block outputs of each agent's actions (a_t of eq. (6) is sliders, then tensions).
std::vector<learning::PolicyBlock::ActionOutput> ActionOutputsOf(learning::Agent agent);

// The learning environment of `agent`, with the non-learned blocks the paper pairs it with:
//  - tau: sliders fixed at 0;
//  - end-to-end: episodes start from the initial-point optimisation of the sliders;
//  - slider: tensions by computed torque, l_s* of eq. (10) from the Ipopt priors;
//  - tension: sliders from the Ipopt priors (pi3), or from the slider policy at `slider_policy`
//    (pi4) when it is not empty.
// Every episode but tau's starts the sliders at the initial-point optimum of its first pose.
learning::CdprEnvironment MakeAgentEnvironment(const ToolConfig& config, learning::Agent agent,
                                               const std::string& slider_policy);

}  // namespace rcdpr::tool
