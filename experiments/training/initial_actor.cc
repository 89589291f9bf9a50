#include "experiments/training/initial_actor.h"

#include <algorithm>
#include <stdexcept>

#include "cdpr/learning/policy_block.h"
#include "experiments/training/training_setting.h"

namespace rcdpr::experiments {
namespace {

std::string SliderSourceOf(const std::string& slider_policy) {
  return slider_policy.empty() ? "the Ipopt priors" : "a slider policy";
}

}  // namespace

InitialActor LoadInitialActor(const std::string& path, cdpr::Agent agent, const std::string& slider_policy,
                              const ExperimentConfig& config) {
  InitialActor initial{cdpr::PolicyBlock::LoadPolicy(path, cdpr::ActionSizeOf(agent))};
  CheckActorFits(initial.policy, path, agent, config);
  const std::string where = path + ": ";
  if (agent == cdpr::Agent::kTension) {
    const auto& strings = initial.policy.metadata().strings;
    const auto trained_on = strings.find("slider_policy");
    const std::string recorded = trained_on == strings.end() ? std::string() : trained_on->second;
    if (recorded.empty() != slider_policy.empty()) {
      throw std::runtime_error(where + "a tension actor trained on " + SliderSourceOf(recorded) +
                               ", where this run's sliders come from " + SliderSourceOf(slider_policy));
    }
  }
  const cdpr::ObservationScaling scaling = cdpr::PolicyBlock::ScalingOf(initial.policy);
  initial.observation = scaling.variant;
  const cdpr::ObservationScaling own = cdpr::MakeObservationScaling(
      config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s, config.learning.scales, scaling.variant);
  if (scaling.offset.cast<float>() != own.offset.cast<float>() ||
      scaling.scale.cast<float>() != own.scale.cast<float>()) {
    throw std::runtime_error(where +
                             "its observation scaling differs from this configuration's (learning.observation "
                             "and the robot's ranges)");
  }
  const std::vector<learning::Activation>& activations = initial.policy.actor().activations();
  const bool one_hidden_activation = std::all_of(activations.begin(), activations.end() - 1,
                                                 [&](learning::Activation a) { return a == activations.front(); });
  if (activations.size() < 2 || activations.back() != learning::Activation::kTanh || !one_hidden_activation) {
    throw std::runtime_error(where + "its actor " + initial.policy.actor().DescribeShape() +
                             " is not a TD3 actor (hidden layers of one activation and a tanh output)");
  }
  return initial;
}

learning::Td3Config WithActorShapeOf(const learning::Td3Config& td3, const learning::ActorPolicy& actor) {
  learning::Td3Config shaped = td3;
  const std::vector<int>& sizes = actor.actor().layer_sizes();
  shaped.actor_hidden_sizes.assign(sizes.begin() + 1, sizes.end() - 1);
  shaped.actor_hidden_activation = actor.actor().activations().front();
  return shaped;
}

}  // namespace rcdpr::experiments
