#include "cdpr/learning/policy_block.h"

#include <stdexcept>

namespace rcdpr::cdpr {

ObservationScaling PolicyBlock::ScalingOf(const learning::ActorPolicy& policy) {
  const auto& strings = policy.metadata().strings;
  const auto named = strings.find("observation");
  ObservationScaling scaling;
  try {
    scaling.variant = named == strings.end() ? ObservationVariant::kEq7 : ParseObservationVariant(named->second);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("PolicyBlock: the policy's metadata 'observation': ") + error.what());
  }
  const int size = ObservationSizeOf(scaling.variant);
  const auto& vectors = policy.metadata().vectors;
  const auto offset = vectors.find("observation_offset");
  const auto scale = vectors.find("observation_scale");
  if (offset == vectors.end() || scale == vectors.end() || offset->second.size() != size ||
      scale->second.size() != size) {
    throw std::invalid_argument("PolicyBlock: the policy carries no " + ObservationVariantName(scaling.variant) +
                                " observation scaling (metadata vectors 'observation_offset' and "
                                "'observation_scale' of size " +
                                std::to_string(size) + ")");
  }
  scaling.offset = offset->second.cast<double>();
  scaling.scale = scale->second.cast<double>();
  return scaling;
}

void PolicyBlock::StoreScaling(const ObservationScaling& scaling, learning::CheckpointMetadata* metadata) {
  metadata->vectors["observation_offset"] = scaling.offset.cast<float>();
  metadata->vectors["observation_scale"] = scaling.scale.cast<float>();
  // Eq. (7) policies keep the record they had before the variants existed (none).
  if (scaling.variant == ObservationVariant::kEq7) {
    metadata->strings.erase("observation");
  } else {
    metadata->strings["observation"] = ObservationVariantName(scaling.variant);
  }
}

learning::ActorPolicy PolicyBlock::LoadPolicy(const std::string& path, int action_size) {
  learning::ActorPolicy policy = learning::ActorPolicy::Load(path);
  ObservationVariant variant = ObservationVariant::kEq7;
  try {
    variant = ScalingOf(policy).variant;
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error("PolicyBlock::LoadPolicy: file '" + path + "': " + error.what());
  }
  return learning::ActorPolicy::Load(path, ObservationSizeOf(variant), action_size);
}

PolicyBlock::PolicyBlock(const learning::ActorPolicy& policy, const CdprModel& model,
                         const std::vector<ActionOutput>& outputs, double control_period_s, std::string name)
    : PolicyBlock(policy, ScalingOf(policy), model, outputs, control_period_s, std::move(name)) {}

PolicyBlock::PolicyBlock(const learning::ActorPolicy& policy, ObservationScaling scaling, const CdprModel& model,
                         const std::vector<ActionOutput>& outputs, double control_period_s, std::string name)
    : ObservationInputBlock(std::move(name), scaling.variant), model_(model), scaling_(std::move(scaling)) {
  const int size = ObservationSizeOf(scaling_.variant);
  if (policy.observation_size() != size) {
    throw std::invalid_argument("PolicyBlock: the policy expects " + std::to_string(policy.observation_size()) +
                                " observations, its observation (" + ObservationVariantName(scaling_.variant) +
                                ") has " + std::to_string(size));
  }
  int covered = 0;
  for (const ActionOutput& output : outputs) {
    if (output.first != covered || output.size <= 0) {
      throw std::invalid_argument("PolicyBlock: output '" + output.name + "' must start at action entry " +
                                  std::to_string(covered) + " and have a size > 0");
    }
    covered += output.size;
  }
  if (covered != policy.action_size()) {
    throw std::invalid_argument("PolicyBlock: the outputs cover " + std::to_string(covered) +
                                " action entries, the policy has " + std::to_string(policy.action_size()));
  }
  const Eigen::VectorXd middle = policy.action_bounds().center().cast<double>();
  const int group = DeclareDiscreteState(middle);
  DeclareScratch(Workspace{policy, Eigen::VectorXd::Zero(size), middle});
  for (const ActionOutput& output : outputs) {
    DeclareVectorOutputPort(
        output.name, output.size,
        [output](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          y = context.get_discrete_state(0).segment(output.first, output.size);
        },
        systems::Prerequisites::DiscreteState());
  }
  DeclarePeriodicDiscreteUpdate(control_period_s, 0.0, group, &PolicyBlock::Act);
}

void PolicyBlock::Act(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> held_action) const {
  Workspace& workspace = context.get_mutable_scratch<Workspace>(0);
  CalcObservation(model_, scaling_, ReadObservationInputs(context), workspace.observation);
  workspace.policy.CalcAction(workspace.observation, workspace.action);
  held_action = workspace.action;
}

}  // namespace rcdpr::cdpr
