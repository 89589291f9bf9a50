#include "experiments/training/initial_actor.h"

#include <algorithm>
#include <stdexcept>

#include "cdpr/learning/policy_block.h"
#include "experiments/training/training_setting.h"

namespace rcdpr::experiments {
InitialActor LoadInitialActor(const std::string& path, cdpr::Agent agent, const std::string& slider_policy,
                              const ExperimentConfig& config) {
  InitialActor initial{cdpr::PolicyBlock::LoadPolicy(path, cdpr::ActionSizeOf(agent))};
  CheckActorFits(initial.policy, path, agent, config);
  const std::string where = path + ": ";
  if (agent == cdpr::Agent::kTension) CheckSliderSource(initial.policy, path, slider_policy.empty(), "this run's");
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
