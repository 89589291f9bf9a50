#include "experiments/config/learning_config.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "experiments/config/table_i.h"

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;
using cdpr::ObservationScales;
using cdpr::PoseErrorScales;
using cdpr::RewardWeights;
using learning::ConfigFields;
using learning::FieldError;
using learning::OffPolicyConfig;
using learning::Td3Config;
using systems::ConfigNode;

double ReadPositive(const ConfigNode& node, const std::string& key) {
  const double value = node.GetDouble(key);
  if (!(value > 0.0)) node.Fail(key, "a value > 0");
  return value;
}

// Replaces the fields of `fields` named in `overrides` by their text; unknown names are errors
// naming `what` the fields are ("a TD3 hyperparameter").
void ApplyOverrides(const ConfigNode& overrides, ConfigFields* fields,
                    const std::string& what = "a TD3 hyperparameter") {
  for (const std::string& key : overrides.Keys()) {
    bool known = false;
    for (auto& [name, value] : *fields) {
      if (name != key) continue;
      value = overrides.GetText(key);
      known = true;
    }
    if (!known) {
      std::string names;
      for (const auto& [name, value] : *fields) names += (names.empty() ? "" : ", ") + name;
      overrides.Fail(key, what + " (" + names + ")");
    }
  }
}

// The fields of `fields` that `has_field` names, in their order.
template <typename HasField>
ConfigFields Select(const ConfigFields& fields, HasField has_field) {
  ConfigFields selected;
  for (const auto& field : fields) {
    if (has_field(field.first)) selected.push_back(field);
  }
  return selected;
}

// Table I's values for `agent`, then each of `overrides` in turn, on TD3's hyperparameters and
// the loop's settings (one "td3" section holds both). The settings are validated after each
// layer, so that an error names the field of the layer that made them invalid.
void ResolveTd3(Agent agent, const std::vector<ConfigNode>& overrides, learning::Td3Config* resolved_td3,
                learning::OffPolicyConfig* resolved_loop) {
  Td3Config td3;
  OffPolicyConfig loop;
  ApplyTableI(agent, &td3, &loop);
  ConfigFields fields = td3.ToFields();
  const ConfigFields loop_fields = loop.ToFields();
  fields.insert(fields.end(), loop_fields.begin(), loop_fields.end());
  for (const ConfigNode& node : overrides) {
    ApplyOverrides(node, &fields);
    try {
      td3 = Td3Config::FromFields(Select(fields, Td3Config::HasField));
      td3.Validate();
      loop = OffPolicyConfig::FromFields(Select(fields, OffPolicyConfig::HasField));
      loop.Validate();
    } catch (const FieldError& e) {
      const std::vector<std::string> keys = node.Keys();
      const bool named_here = std::find(keys.begin(), keys.end(), e.field()) != keys.end();
      node.Fail(named_here ? e.field() : (keys.empty() ? "" : keys.front()),
                "valid TD3 settings for agent '" + AgentName(agent) + "' (" + e.what() + ")");
    }
  }
  *resolved_td3 = td3;
  *resolved_loop = loop;
}

RewardWeights ReadWeights(const ConfigNode& node, Agent agent) {
  RewardWeights w;
  const int count = agent == Agent::kEndToEnd ? 5 : 3;
  double* values[5] = {&w.w1, &w.w2, &w.w3, &w.w4, &w.w5};
  for (int i = 0; i < 5; ++i) *values[i] = 0.0;
  for (int i = 0; i < count; ++i) {
    const std::string key = "w" + std::to_string(i + 1);
    *values[i] = node.GetDouble(key);
    if (!(*values[i] >= 0.0)) node.Fail(key, "a weight >= 0");
  }
  node.RejectUnreadFields();
  return w;
}

// The optional map "pose_error" of `node` (orientation_scale_rad, angular_velocity_scale_rad_per_s,
// both > 0), or `otherwise` when it has none.
PoseErrorScales ReadPoseError(const ConfigNode& node, const PoseErrorScales& otherwise) {
  if (!node.Has("pose_error")) return otherwise;
  const ConfigNode map = node.GetMap("pose_error");
  PoseErrorScales scales;
  scales.orientation_error_rad = ReadPositive(map, "orientation_scale_rad");
  scales.angular_velocity_error_rad_per_s = ReadPositive(map, "angular_velocity_scale_rad_per_s");
  map.RejectUnreadFields();
  return scales;
}

// The optional subsection "imitation": the wrench-space loss's null weight and "dagger" overrides
// of DaggerConfig's fields (its evaluation seeds are the held-out references; its seed is the run's).
ImitationConfig ReadImitation(const ConfigNode& node, const std::vector<std::uint64_t>& evaluation_seeds) {
  ImitationConfig imitation;
  imitation.dagger.evaluation_seeds = evaluation_seeds;
  if (!node.Has("imitation")) return imitation;
  const ConfigNode section = node.GetMap("imitation");
  if (section.Has("null_weight_m_per_n")) {
    imitation.null_weight_m_per_n = section.GetDouble("null_weight_m_per_n");
    if (!(imitation.null_weight_m_per_n >= 0.0)) section.Fail("null_weight_m_per_n", "a weight >= 0 (m per N)");
  }
  if (section.Has("dagger")) {
    const ConfigNode overrides = section.GetMap("dagger");
    for (const char* fixed : {"evaluation_seeds", "seed"}) {
      if (overrides.Has(fixed)) overrides.Fail(fixed, "no value here (the held-out references and the run's --seed)");
    }
    ConfigFields fields = imitation.dagger.ToFields();
    ApplyOverrides(overrides, &fields, "a DAgger setting");
    try {
      imitation.dagger = learning::DaggerConfig::FromFields(fields);
      imitation.dagger.Validate();
    } catch (const FieldError& e) {
      const std::vector<std::string> keys = overrides.Keys();
      const bool named_here = std::find(keys.begin(), keys.end(), e.field()) != keys.end();
      overrides.Fail(named_here ? e.field() : (keys.empty() ? "" : keys.front()),
                     std::string("valid DAgger settings (") + e.what() + ")");
    }
  }
  section.RejectUnreadFields();
  return imitation;
}

}  // namespace

LearningConfig ReadLearningConfig(const systems::ConfigFile& file) {
  const ConfigNode node = file.Section("learning");
  LearningConfig config;
  const ConfigNode observation = node.GetMap("observation");
  config.scales.angle_scale_rad = ReadPositive(observation, "angle_scale_rad");
  config.scales.angular_velocity_scale_rad_per_s = ReadPositive(observation, "angular_velocity_scale_rad_per_s");
  config.scales.position_error_scale_m = ReadPositive(observation, "position_error_scale_m");
  config.scales.velocity_error_scale_m_per_s = ReadPositive(observation, "velocity_error_scale_m_per_s");
  // The feed-forward observation's scales; optional, for the configurations written before it.
  if (observation.Has("acceleration_scale_m_per_s2")) {
    config.scales.acceleration_scale_m_per_s2 = ReadPositive(observation, "acceleration_scale_m_per_s2");
  }
  if (observation.Has("angular_acceleration_scale_rad_per_s2")) {
    config.scales.angular_acceleration_scale_rad_per_s2 =
        ReadPositive(observation, "angular_acceleration_scale_rad_per_s2");
  }
  observation.RejectUnreadFields();
  config.pose_error = ReadPoseError(node, PoseErrorScales{});
  config.max_position_error_m = ReadPositive(node, "max_position_error_m");
  config.termination_reward_per_step = node.GetDouble("termination_reward_per_step");
  if (!(config.termination_reward_per_step <= 0.0)) node.Fail("termination_reward_per_step", "a reward <= 0 (a cost)");
  // Each evaluation trajectory is one episode at every evaluation: 1000 is 100 times the default
  // (and 10 times compare's 100 references). Checkpoints at most every 10^6 episodes
  // (OffPolicyConfig's largest run).
  config.evaluation_trajectories = node.GetInt("evaluation_trajectories", 1, 1000);
  config.first_evaluation_seed =
      static_cast<std::uint64_t>(node.GetInt("first_evaluation_seed", 0, std::numeric_limits<int>::max()));
  config.checkpoint_every_episodes = node.GetInt("checkpoint_every_episodes", 1, 1000000);
  config.domain_randomization = ReadDomainRandomization(node);
  const ConfigNode common = node.GetMap("td3");
  const ConfigNode agents = node.GetMap("agents");
  // The optional "fine_tuning: {td3: {...}}": the last layer of a run from a given actor.
  std::vector<ConfigNode> fine_tuning;
  if (node.Has("fine_tuning")) {
    const ConfigNode section = node.GetMap("fine_tuning");
    fine_tuning.push_back(section.GetMap("td3"));
    section.RejectUnreadFields();
  }
  std::vector<std::uint64_t> evaluation_seeds;
  for (int i = 0; i < config.evaluation_trajectories; ++i) {
    evaluation_seeds.push_back(config.first_evaluation_seed + static_cast<std::uint64_t>(i));
  }
  const auto resolve = [&](Agent agent, std::vector<ConfigNode> layers, AgentTrainingConfig* training) {
    ResolveTd3(agent, layers, &training->td3, &training->loop);
    layers.insert(layers.end(), fine_tuning.begin(), fine_tuning.end());
    ResolveTd3(agent, layers, &training->fine_tuning_td3, &training->fine_tuning_loop);
    training->loop.evaluation_seeds = evaluation_seeds;
    training->fine_tuning_loop.evaluation_seeds = evaluation_seeds;
  };
  for (Agent agent : {Agent::kTau, Agent::kEndToEnd, Agent::kSlider, Agent::kTension}) {
    const ConfigNode section = agents.GetMap(AgentName(agent));
    AgentTrainingConfig training;
    training.weights = ReadWeights(section.GetMap("reward"), agent);
    training.pose_error = ReadPoseError(section, config.pose_error);
    const ConfigNode own = section.GetMap("td3");
    resolve(agent, {common, own}, &training);
    if (agent == Agent::kTension) {
      config.tension_on_priors = training;
      if (section.Has("on_priors")) {
        const ConfigNode on_priors = section.GetMap("on_priors");
        config.tension_on_priors.pose_error = ReadPoseError(on_priors, training.pose_error);
        if (on_priors.Has("td3")) resolve(agent, {common, own, on_priors.GetMap("td3")}, &config.tension_on_priors);
        on_priors.RejectUnreadFields();
      }
    }
    section.RejectUnreadFields();
    config.agents[agent] = training;
  }
  agents.RejectUnreadFields();
  config.imitation = ReadImitation(node, evaluation_seeds);
  node.RejectUnreadFields();
  return config;
}

}  // namespace rcdpr::experiments
