#include "experiments/training/training_setting.h"

#include <map>
#include <sstream>
#include <stdexcept>

#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

std::string Value(double value) { return systems::FormatShortest(value); }

void AddVector(SettingFields* fields, const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& values) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i) text += (i ? " " : "") + Value(values[i]);
  fields->emplace_back(name, text);
}

}  // namespace

SettingFields DeploymentFields(const ExperimentConfig& config) {
  const cdpr::CdprParameters& robot = config.cdpr.robot;
  SettingFields fields = {{"robot.frame_side_m", Value(robot.frame_side_m)}};
  for (int i = 0; i < cdpr::kNumCables; ++i) {
    const cdpr::CableMount& cable = robot.cables[i];
    const std::string prefix = "robot.cables[" + std::to_string(i) + "].";
    AddVector(&fields, prefix + "rail_origin_m", cable.rail_origin_m);
    fields.emplace_back(prefix + "rail_angle_rad", Value(cable.rail_angle_rad));
    AddVector(&fields, prefix + "attachment_m", cable.attachment_m);
  }
  const std::vector<std::pair<const char*, double>> numbers = {
      {"robot.slider_min_m", robot.slider_min_m},
      {"robot.slider_max_m", robot.slider_max_m},
      {"robot.platform_width_m", robot.platform_width_m},
      {"robot.platform_height_m", robot.platform_height_m},
      {"robot.mass_kg", robot.mass_kg},
      {"robot.inertia_kg_m2", robot.inertia_kg_m2},
      {"robot.linear_damping_n_s_per_m", robot.linear_damping_n_s_per_m},
      {"robot.angular_damping_n_m_s_per_rad", robot.angular_damping_n_m_s_per_rad},
      {"robot.tension_min_n", robot.tension_min_n},
      {"robot.tension_max_n", robot.tension_max_n},
      {"robot.slider_speed_limit_m_per_s", robot.slider_speed_limit_m_per_s},
      {"simulation.control_period_s", config.cdpr.simulation.control_period_s}};
  for (const auto& [name, value] : numbers) fields.emplace_back(name, Value(value));
  return fields;
}

learning::CheckpointMetadata MakePolicyMetadata(const ExperimentConfig& config, cdpr::Agent agent,
                                                const std::string& slider_policy, const std::string& config_path,
                                                std::uint64_t seed, cdpr::ObservationVariant observation) {
  learning::CheckpointMetadata metadata;
  metadata.strings["agent"] = cdpr::AgentName(agent);
  metadata.strings["config"] = config_path;
  metadata.strings["seed"] = std::to_string(seed);
  metadata.strings["slider_policy"] = slider_policy;
  RecordDeploymentFields(config, &metadata);
  if (config.learning.domain_randomization.Enabled()) {
    metadata.strings["domain_randomization"] = FormatDomainRandomization(config.learning.domain_randomization);
  }
  cdpr::PolicyBlock::StoreScaling(
      cdpr::MakeObservationScaling(config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s, config.learning.scales,
                                   observation),
      &metadata);
  return metadata;
}

SettingFields TrainingFields(const ExperimentConfig& config, cdpr::Agent agent, const std::string& slider_policy) {
  SettingFields fields = DeploymentFields(config);
  const systems::IntegratorConfig& integrator = config.cdpr.simulation.integrator;
  const cdpr::TrajectoryConfig& trajectory = config.cdpr.trajectory;
  const experiments::LearningConfig& learning = config.learning;
  const cdpr::RewardWeights& weights = learning.For(agent, slider_policy.empty()).weights;
  const cdpr::PoseErrorScales& pose_error = learning.For(agent, slider_policy.empty()).pose_error;
  fields.emplace_back("agent", cdpr::AgentName(agent));
  fields.emplace_back("slider_block", agent != cdpr::Agent::kTension ? "-"
                                      : slider_policy.empty()        ? "priors"
                                                                     : "slider policy " + slider_policy);
  AddVector(&fields, "noise.sigmas", config.cdpr.noise.sigmas);
  const std::vector<std::pair<const char*, double>> numbers = {
      {"simulation.dynamics_period_s", config.cdpr.simulation.dynamics_period_s},
      {"simulation.integrator.type", static_cast<double>(integrator.type)},
      {"simulation.integrator.relative_tolerance", integrator.relative_tolerance},
      {"simulation.integrator.absolute_tolerance", integrator.absolute_tolerance},
      {"simulation.integrator.max_step_s", integrator.max_step_s},
      {"simulation.integrator.fixed_step_s", integrator.fixed_step_s},
      {"trajectory.peak_speed_m_per_s", trajectory.peak_speed_m_per_s},
      {"trajectory.num_waypoints", static_cast<double>(trajectory.num_waypoints)},
      {"trajectory.spacing_min_m", trajectory.spacing_min_m},
      {"trajectory.spacing_max_m", trajectory.spacing_max_m},
      {"trajectory.kappa_margin", trajectory.kappa_margin},
      {"trajectory.workspace_margin_m", trajectory.workspace_margin_m},
      {"trajectory.max_attempts", static_cast<double>(trajectory.max_attempts)},
      {"learning.scales.angle_scale_rad", learning.scales.angle_scale_rad},
      {"learning.scales.angular_velocity_scale_rad_per_s", learning.scales.angular_velocity_scale_rad_per_s},
      {"learning.scales.position_error_scale_m", learning.scales.position_error_scale_m},
      {"learning.scales.velocity_error_scale_m_per_s", learning.scales.velocity_error_scale_m_per_s},
      {"learning.pose_error.orientation_scale_rad", pose_error.orientation_error_rad},
      {"learning.pose_error.angular_velocity_scale_rad_per_s", pose_error.angular_velocity_error_rad_per_s},
      {"learning.max_position_error_m", learning.max_position_error_m},
      {"learning.termination_reward_per_step", learning.termination_reward_per_step},
      {"learning.evaluation_trajectories", static_cast<double>(learning.evaluation_trajectories)},
      {"learning.first_evaluation_seed", static_cast<double>(learning.first_evaluation_seed)},
      {"learning.weights.w1", weights.w1},
      {"learning.weights.w2", weights.w2},
      {"learning.weights.w3", weights.w3},
      {"learning.weights.w4", weights.w4},
      {"learning.weights.w5", weights.w5}};
  for (const auto& [name, value] : numbers) fields.emplace_back(name, Value(value));
  AddVector(&fields, "controller.position_gain_per_s2", config.cdpr.controller.position_gain_per_s2);
  AddVector(&fields, "controller.velocity_gain_per_s", config.cdpr.controller.velocity_gain_per_s);
  for (const DeviationRange& range : learning.domain_randomization.ranges) {
    fields.emplace_back("learning.domain_randomization." + range.field, Value(range.low) + "," + Value(range.high));
  }
  return fields;
}

void CheckSliderSource(const learning::ActorPolicy& policy, const std::string& path, bool on_priors,
                       const std::string& user) {
  const auto& strings = policy.metadata().strings;
  const auto recorded = strings.find("slider_policy");
  if (recorded == strings.end() || recorded->second.empty() == on_priors) return;
  const auto source = [](bool priors) { return priors ? std::string("the Ipopt priors") : "a slider policy"; };
  throw std::runtime_error(path + ": a tension actor trained on " + source(!on_priors) + ", where " + user +
                           " sliders come from " + source(on_priors));
}

void CheckActorFits(const learning::ActorPolicy& policy, const std::string& path, cdpr::Agent agent,
                    const ExperimentConfig& config) {
  const auto& strings = policy.metadata().strings;
  const auto trained_as = strings.find("agent");
  const std::string expected = cdpr::AgentName(agent);
  if (trained_as == strings.end() || trained_as->second != expected) {
    throw std::runtime_error(path + ": holds " +
                             (trained_as == strings.end() ? std::string("an actor of no recorded agent")
                                                          : "an actor of agent " + trained_as->second) +
                             ", where an actor of agent " + expected + " is needed");
  }
  const auto trained_with = strings.find(kTrainedWithKey);
  if (trained_with == strings.end()) {
    throw std::runtime_error(path +
                             ": written before policy files recorded the robot they were trained with; "
                             "convert it once with: rcdpr convert-policy --policy " +
                             path + " --config <the configuration it was trained with>");
  }
  const std::string differences =
      DescribeSettingDifferences(ParseSettingFields(trained_with->second), DeploymentFields(config));
  if (!differences.empty()) {
    throw std::runtime_error(path + ": trained on another robot or control period than this configuration's (" +
                             differences + ")");
  }
}

void RecordDeploymentFields(const ExperimentConfig& config, learning::CheckpointMetadata* metadata) {
  metadata->strings[kTrainedWithKey] = FormatSettingFields(DeploymentFields(config));
}

std::string FormatSettingFields(const SettingFields& fields) {
  std::string text;
  for (const auto& [name, value] : fields) text += name + "=" + value + "\n";
  return text;
}

SettingFields ParseSettingFields(const std::string& text) {
  SettingFields fields;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto equals = line.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw std::runtime_error("a malformed training-setting line '" + line + "'");
    }
    fields.emplace_back(line.substr(0, equals), line.substr(equals + 1));
  }
  return fields;
}

std::string DescribeSettingDifferences(const SettingFields& recorded, const SettingFields& current) {
  const std::map<std::string, std::string> before(recorded.begin(), recorded.end());
  const std::map<std::string, std::string> now(current.begin(), current.end());
  std::string differences;
  auto add = [&differences](const std::string& text) { differences += (differences.empty() ? "" : "; ") + text; };
  for (const auto& [name, value] : current) {
    const auto found = before.find(name);
    if (found == before.end()) {
      add(name + ": not recorded, this configuration has " + value);
    } else if (found->second != value) {
      add(name + ": trained with " + found->second + ", this configuration has " + value);
    }
  }
  for (const auto& [name, value] : recorded) {
    if (now.count(name) == 0) add(name + ": trained with " + value + ", not in this configuration");
  }
  return differences;
}

}  // namespace rcdpr::experiments
