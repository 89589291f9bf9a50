#include "experiments/training/agent_environment.h"

#include <memory>

#include "cdpr/controllers/computed_torque_controller.h"
#include "experiments/training/training_setting.h"
#include "optim/slider_prior_block.h"

namespace rcdpr::experiments {

using cdpr::Agent;

cdpr::CdprEnvironment MakeAgentEnvironment(const ExperimentConfig& config, Agent agent,
                                           const std::string& slider_policy, AgentEnvironmentOptions options) {
  const cdpr::CdprConfig& cdpr = config.cdpr;
  const cdpr::CdprModel model(cdpr.robot);
  const double period = cdpr.simulation.control_period_s;
  cdpr::CdprEnvironmentSpec spec;
  spec.agent = agent;
  const experiments::AgentTrainingConfig& training = config.learning.For(agent, slider_policy.empty());
  spec.weights = training.weights;
  spec.scales = config.learning.scales;
  spec.pose_error = training.pose_error;
  spec.max_position_error_m = config.learning.max_position_error_m;
  spec.termination_reward_per_step = config.learning.termination_reward_per_step;
  spec.observation = options.observation;
  spec.teacher_block = std::move(options.teacher);
  if (agent != Agent::kTau) {
    auto optimizer = std::make_shared<optim::InitialPointOptimizer>(model, config.prior);
    spec.initial_sliders = [optimizer](const Eigen::Vector3d& start) { return optimizer->Solve(start).sliders_m; };
  }
  const optim::SliderPriorBlock* prior = nullptr;
  if (agent == Agent::kSlider) {
    spec.tension_block = std::make_unique<cdpr::ComputedTorqueController>(model, cdpr.controller, period);
    auto block = std::make_unique<optim::SliderPriorBlock>(model, config.prior, period);
    prior = block.get();
    spec.prior_block = std::move(block);
  }
  if (agent == Agent::kTension) {
    if (slider_policy.empty()) {
      auto block = std::make_unique<optim::SliderPriorBlock>(model, config.prior, period);
      prior = block.get();
      spec.slider_block = std::move(block);
    } else {
      const learning::ActorPolicy policy =
          cdpr::PolicyBlock::LoadPolicy(slider_policy, cdpr::ActionSizeOf(Agent::kSlider));
      CheckActorFits(policy, slider_policy, Agent::kSlider, config);
      spec.slider_block = std::make_unique<cdpr::PolicyBlock>(policy, model, cdpr::ActionOutputsOf(Agent::kSlider),
                                                              period, "slider_policy");
    }
  }
  if (prior != nullptr) {
    // The priors start warm from the initial-point optimum.
    spec.on_reset = [prior](const diagrams::Diagram& environment, systems::Context* root,
                            const Eigen::Vector4d& sliders) {
      prior->SetInitialSolution(&environment.GetMutableSubsystemContext(*prior, root), sliders);
    };
  }
  return cdpr::MakeCdprEnvironment(cdpr, std::move(spec));
}

}  // namespace rcdpr::experiments
