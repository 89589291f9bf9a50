#include "examples/rcdpr/policy_set.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "examples/rcdpr/agent_setup.h"
#include "learning/policy_block.h"
#include "optim/slider_prior_block.h"
#include "systems/controllers/computed_torque_controller.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/sequence_source.h"

namespace rcdpr::tool {

using learning::Agent;

const std::vector<std::string>& TrainedPolicies::FileNames() {
  static const std::vector<std::string> names = {"tau.policy", "end-to-end.policy", "slider.policy",
                                                 "tension-priors.policy", "tension-slider.policy"};
  return names;
}

TrainedPolicies TrainedPolicies::Load(const std::string& directory, const std::vector<std::string>& policies) {
  auto load = [&directory](const std::string& name, int actions) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    if (!std::filesystem::exists(path)) {
      std::string expected;
      for (const auto& file : FileNames()) expected += (expected.empty() ? "" : ", ") + file;
      throw std::runtime_error(path + ": no such policy file (the policies folder holds " + expected +
                               "; make them with rcdpr train)");
    }
    return std::make_shared<const learning::ActorPolicy>(
        learning::ActorPolicy::Load(path, learning::kObservationSize, actions));
  };
  auto runs = [&policies](const char* name) {
    return std::find(policies.begin(), policies.end(), name) != policies.end();
  };
  TrainedPolicies trained;
  if (runs("pi1")) trained.tau = load("tau.policy", 4);
  if (runs("pi2")) trained.end_to_end = load("end-to-end.policy", 8);
  if (runs("pi3")) trained.tension_priors = load("tension-priors.policy", 4);
  if (runs("pi4")) {
    trained.slider = load("slider.policy", 4);
    trained.tension_slider = load("tension-slider.policy", 4);
  }
  return trained;
}

const std::vector<PolicyDefinition>& PaperPolicies() {
  static const std::vector<PolicyDefinition> policies = {
      {"pi0", "Ipopt priors + computed torque (model-based reference)", true, true},
      {"pi1", "pi_tau: tensions only, sliders fixed at 0", false},
      {"pi2", "pi_{ls,tau}: end-to-end", true},
      {"pi3", "dpi_tau o dpi*_ls: tension agent on the Ipopt priors", true, true},
      {"pi4", "dpi_tau o dpi_ls: tension agent on the slider agent", true}};
  return policies;
}

diagrams::ControllerBlocks MakePolicyBlocks(const std::string& policy, const ToolConfig& config,
                                            const TrainedPolicies& policies, const optim::SliderPriorSchedule* priors) {
  const systems::CdprModel model(config.cdpr.robot);
  const double period = config.cdpr.simulation.control_period_s;
  auto actor = [&](const std::shared_ptr<const learning::ActorPolicy>& trained, Agent agent, const std::string& name) {
    if (trained == nullptr) {
      throw std::logic_error("MakePolicyBlocks: " + policy + " needs an actor that TrainedPolicies::Load did not load");
    }
    return std::make_unique<learning::PolicyBlock>(*trained, model, ActionOutputsOf(agent), period, name);
  };
  auto prior_block = [&]() -> std::unique_ptr<systems::System> {
    if (priors == nullptr) return std::make_unique<optim::SliderPriorBlock>(model, config.prior, period);
    auto playback =
        std::make_unique<systems::SequenceSource>("slider_command", priors->sliders_m, period, priors->initial_sliders_m);
    playback->set_name("slider_prior");
    return playback;
  };
  diagrams::ControllerBlocks blocks;
  if (policy == "pi0") {
    blocks.slider = prior_block();
    blocks.tension = std::make_unique<systems::ComputedTorqueController>(model, config.cdpr.controller, period);
  } else if (policy == "pi1") {
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.slider->set_name("fixed_sliders");
    blocks.tension = actor(policies.tau, Agent::kTau, "tau_policy");
  } else if (policy == "pi2") {
    blocks.combined = actor(policies.end_to_end, Agent::kEndToEnd, "end_to_end_policy");
  } else if (policy == "pi3") {
    blocks.slider = prior_block();
    blocks.tension = actor(policies.tension_priors, Agent::kTension, "tension_policy");
  } else if (policy == "pi4") {
    blocks.slider = actor(policies.slider, Agent::kSlider, "slider_policy");
    blocks.tension = actor(policies.tension_slider, Agent::kTension, "tension_policy");
  } else {
    throw std::invalid_argument("MakePolicyBlocks: unknown policy '" + policy + "' (expected pi0 ... pi4)");
  }
  return blocks;
}

}  // namespace rcdpr::tool
