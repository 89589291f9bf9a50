#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagrams/closed_loop.h"
#include "examples/rcdpr/tool_config.h"
#include "learning/actor_policy.h"
#include "optim/slider_prior_schedule.h"
#include "systems/framework/context.h"

namespace rcdpr::tool {

// The trained actors of the paper's policies, as files in one folder (examples/policies/):
// tau.policy (A_tau), end-to-end.policy (A_{ls,tau}), slider.policy (dA_ls), tension-priors.policy
// (dA_tau trained with the Ipopt priors) and tension-slider.policy (dA_tau trained with dA_ls).
struct TrainedPolicies {
  // Loads the files that the named policies (pi0 ... pi4) run, checking each one's sizes; throws
  // std::runtime_error naming a missing or mismatched file. The others stay null.
  static TrainedPolicies Load(const std::string& directory, const std::vector<std::string>& policies);
  static const std::vector<std::string>& FileNames();

  std::shared_ptr<const learning::ActorPolicy> tau, end_to_end, slider, tension_priors, tension_slider;
};

// One policy of DESIGN.md section 6 (pi0 ... pi4): which blocks fill the closed loop's slots.
struct PolicyDefinition {
  std::string name;         // "pi0" ...
  std::string description;  // e.g. "dpi_tau o dpi*_ls"
  bool starts_from_initial_point = true;  // sliders start at the first pose's prior (else at 0)
  bool runs_on_priors = false;            // the slider slot holds the Ipopt priors
};

const std::vector<PolicyDefinition>& PaperPolicies();

// The controller blocks of `policy` (by name) for the closed loop. The slider priors of pi0 and pi3
// are played back from `priors` when given (a SequenceSource named "slider_prior"), else solved
// online by a SliderPriorBlock.
diagrams::ControllerBlocks MakePolicyBlocks(const std::string& policy, const ToolConfig& config,
                                            const TrainedPolicies& policies,
                                            const optim::SliderPriorSchedule* priors = nullptr);

}  // namespace rcdpr::tool
