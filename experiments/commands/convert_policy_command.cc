#include "experiments/commands/convert_policy_command.h"

#include <cstdio>
#include <iostream>

#include "cdpr/learning/cdpr_environment.h"
#include "cdpr/learning/policy_block.h"
#include "experiments/commands/command_line.h"
#include "experiments/config/shipped_files.h"
#include "experiments/training/training_setting.h"

namespace rcdpr::experiments {

int RunConvertPolicyCommand(const std::string& program, const std::vector<std::string>& arguments) {
  CommandLine line(program + " convert-policy",
                   "Converts a policy file written before policy files recorded the robot they were trained with:\n"
                   "adds the robot and control period of --config (the configuration it was trained with) to it.\n"
                   "Nothing is retrained. The file must be an actor of a Table I agent (its metadata names one) and\n"
                   "the observation scaling it carries must be the one --config gives, which a configuration with\n"
                   "another frame, other limits or another peak speed would not. A file that already records the\n"
                   "robot it was trained with is never rewritten: a --config of that robot has nothing to add, any\n"
                   "other is an error naming the fields that differ.",
                   {{"policy", "FILE", "the policy file", "", true},
                    {"config", "FILE", "the configuration it was trained with", ShippedPath("config/default.yaml")},
                    {"out", "FILE", "where to write the converted file (default: in place, atomically)", ""}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const std::string path = line.Get("policy");
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  const learning::ActorPolicy policy = learning::ActorPolicy::Load(path);
  const auto agent_entry = policy.metadata().strings.find("agent");
  if (agent_entry == policy.metadata().strings.end()) {
    throw std::runtime_error(path + ": names no agent in its metadata, so it is not an actor rcdpr train wrote");
  }
  const cdpr::Agent agent = cdpr::ParseAgent(agent_entry->second);
  if (policy.action_size() != cdpr::ActionSizeOf(agent) || policy.observation_size() != cdpr::kObservationSize) {
    throw std::runtime_error(path + ": an actor of agent " + agent_entry->second + " with the wrong shape");
  }
  const cdpr::ObservationScaling stored = cdpr::PolicyBlock::ScalingOf(policy);
  const cdpr::ObservationScaling expected = cdpr::MakeObservationScaling(
      config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s, config.learning.scales);
  if (stored.offset.cast<float>() != expected.offset.cast<float>() ||
      stored.scale.cast<float>() != expected.scale.cast<float>()) {
    throw std::runtime_error(path + ": its observation scaling is not the one " + line.Get("config") +
                             " gives: it was trained with another configuration");
  }
  learning::CheckpointMetadata metadata = policy.metadata();
  const auto record = metadata.strings.find(kTrainedWithKey);
  if (record != metadata.strings.end()) {
    const std::string differences =
        DescribeSettingDifferences(ParseSettingFields(record->second), DeploymentFields(config));
    if (!differences.empty()) {
      throw std::runtime_error(path + ": already records the robot it was trained with, which is not " +
                               line.Get("config") + "'s (" + differences +
                               "); convert-policy adds a missing record and never rewrites one");
    }
    std::printf("%s: agent %s, already records the robot of %s; nothing to convert, nothing written\n", path.c_str(),
                agent_entry->second.c_str(), line.Get("config").c_str());
    return 0;
  }
  RecordDeploymentFields(config, &metadata);
  const learning::ActorPolicy converted(policy.actor(), policy.action_bounds(), metadata);
  const std::string out = line.Has("out") ? line.Get("out") : path;
  converted.Save(out);
  std::printf("%s: agent %s, recorded the robot of %s; wrote %s\n", path.c_str(), agent_entry->second.c_str(),
              line.Get("config").c_str(), out.c_str());
  return 0;
}

}  // namespace rcdpr::experiments
