#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"
#include "learning/networks/actor_policy.h"

namespace rcdpr::experiments {

// A record, kept in policy files and training checkpoints, of the configuration values that give a
// trained actor its meaning, so that using it where they differ is an error that names the field
// ("robot.mass_kg: trained with 0.1, this configuration has 0.2") instead of a silently wrong
// result. Fields are named after the configuration file's (the rail angles in radians, as
// "rail_angle_rad"); values are written exactly (systems::FormatShortest).
using SettingFields = std::vector<std::pair<std::string, std::string>>;

// What fixes the meaning of a deployed actor's observation and action: the robot (every
// parameter) and the control period. (The eq. (7) scaling travels in the policy itself.) Stored
// in every policy file as "trained_with".
SettingFields DeploymentFields(const ExperimentConfig& config);

// The policy-file metadata key of DeploymentFields.
inline constexpr const char* kTrainedWithKey = "trained_with";
// Stores DeploymentFields(config) in a policy's metadata.
void RecordDeploymentFields(const ExperimentConfig& config, learning::CheckpointMetadata* metadata);
// Throws std::runtime_error naming `path` unless `policy` is an actor of `agent` (metadata "agent")
// trained with this configuration's DeploymentFields, naming every field that differs; a policy
// file without the record (written before it existed) is refused with how to convert it.
// Throws std::runtime_error naming `path` unless the tension actor `policy` was trained on the
// sliders `on_priors` says: the Ipopt priors (its metadata's slider_policy empty) or a slider policy
// (slider_policy names it). `user` says whose sliders they are ("this run's", "controller pi3's").
// A file that records no slider_policy (written before it was recorded) passes.
void CheckSliderSource(const learning::ActorPolicy& policy, const std::string& path, bool on_priors,
                       const std::string& user);

void CheckActorFits(const learning::ActorPolicy& policy, const std::string& path, cdpr::Agent agent,
                    const ExperimentConfig& config);

// DeploymentFields and what else changes what is learned: the dynamics period, the plant's
// integrator and noise, the references, the observation scales, the agent's reward weights,
// termination, the evaluation references, computed torque's gains (the slider agent's tensions),
// and which slider block the tension agent trains on. (The TD3 settings are checked by the trainer itself.)
// Stored in every training checkpoint as "training_setting" and checked on --resume.
SettingFields TrainingFields(const ExperimentConfig& config, cdpr::Agent agent, const std::string& slider_policy);
// The training-checkpoint metadata key of TrainingFields.
inline constexpr const char* kTrainingSettingKey = "training_setting";

// What every trained actor's policy file records (rcdpr train): "agent", "config" (the file's
// path), "seed", "slider_policy", the DeploymentFields, the domain randomisation when there is one,
// and the observation (variant and scaling, cdpr::PolicyBlock::StoreScaling).
learning::CheckpointMetadata MakePolicyMetadata(const ExperimentConfig& config, cdpr::Agent agent,
                                                const std::string& slider_policy, const std::string& config_path,
                                                std::uint64_t seed, cdpr::ObservationVariant observation);

// "name=value" lines, and back (throws std::runtime_error for a malformed line).
std::string FormatSettingFields(const SettingFields& fields);
SettingFields ParseSettingFields(const std::string& text);

// Each field whose value differs between `recorded` and `current`, or that only one has, as
// "field: trained with A, this configuration has B", joined by "; "; empty when they agree.
std::string DescribeSettingDifferences(const SettingFields& recorded, const SettingFields& current);

}  // namespace rcdpr::experiments
