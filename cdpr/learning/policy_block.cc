#include "cdpr/learning/policy_block.h"

#include <stdexcept>

namespace rcdpr::cdpr {

ObservationScaling PolicyBlock::ScalingOf(const learning::ActorPolicy& policy) {
  const auto& vectors = policy.metadata().vectors;
  const auto offset = vectors.find("observation_offset");
  const auto scale = vectors.find("observation_scale");
  if (offset == vectors.end() || scale == vectors.end() || offset->second.size() != kObservationSize ||
      scale->second.size() != kObservationSize) {
    throw std::invalid_argument(
        "PolicyBlock: the policy carries no eq. (7) observation scaling (metadata vectors "
        "'observation_offset' and 'observation_scale' of size 22)");
  }
  ObservationScaling scaling;
  scaling.offset = offset->second.cast<double>();
  scaling.scale = scale->second.cast<double>();
  return scaling;
}

void PolicyBlock::StoreScaling(const ObservationScaling& scaling, learning::CheckpointMetadata* metadata) {
  metadata->vectors["observation_offset"] = scaling.offset.cast<float>();
  metadata->vectors["observation_scale"] = scaling.scale.cast<float>();
}

PolicyBlock::PolicyBlock(const learning::ActorPolicy& policy, const CdprModel& model,
                         const std::vector<ActionOutput>& outputs, double control_period_s, std::string name)
    : ObservationInputBlock(std::move(name)), model_(model), scaling_(ScalingOf(policy)) {
  if (policy.observation_size() != kObservationSize) {
    throw std::invalid_argument("PolicyBlock: the policy expects " + std::to_string(policy.observation_size()) +
                                " observations, eq. (7) has " + std::to_string(kObservationSize));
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
  DeclareScratch(Workspace{policy, Eigen::VectorXd::Zero(kObservationSize), middle});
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
