#include "learning/networks/actor_policy.h"

#include <stdexcept>
#include <utility>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"

namespace rcdpr::learning {

ActorPolicy::ActorPolicy(Mlp actor, ActionBounds action_bounds, CheckpointMetadata metadata)
    : actor_(std::move(actor)),
      action_bounds_(std::move(action_bounds)),
      metadata_(std::move(metadata)),
      workspace_(actor_, 1),
      observation_float_(Eigen::VectorXf::Zero(actor_.input_size())),
      action_float_(Eigen::VectorXf::Zero(actor_.output_size())) {
  if (actor_.output_size() != action_bounds_.size() || actor_.activations().back() != Activation::kTanh) {
    throw std::invalid_argument("ActorPolicy::ActorPolicy: actor must end in a tanh layer of " +
                                std::to_string(action_bounds_.size()) + " outputs, one per action dimension (got " +
                                actor_.DescribeShape() + ")");
  }
}

ActorPolicy ActorPolicy::Load(const std::string& path) {
  const std::string caller = "ActorPolicy::Load";
  BinaryReader reader(ReadCheckpointFile(path, CheckpointKind::kPolicy, caller), caller + ": file '" + path + "'");
  const Eigen::VectorXf low = reader.ReadFloatVector("action low");
  const Eigen::VectorXf high = reader.ReadFloatVector("action high");
  Mlp actor = Mlp::ReadFrom(&reader, "actor");
  CheckpointMetadata metadata = CheckpointMetadata::ReadFrom(&reader);
  reader.ExpectEnd();
  try {
    return ActorPolicy(std::move(actor), ActionBounds(low, high), std::move(metadata));
  } catch (const std::invalid_argument& error) {
    reader.Fail(std::string("inconsistent policy: ") + error.what());
  }
}

ActorPolicy ActorPolicy::Load(const std::string& path, int observation_size, int action_size) {
  ActorPolicy policy = Load(path);
  if (policy.observation_size() != observation_size || policy.action_size() != action_size) {
    throw std::runtime_error("ActorPolicy::Load: file '" + path + "': wrong shape: the policy maps " +
                             std::to_string(policy.observation_size()) + " observations to " +
                             std::to_string(policy.action_size()) + " actions (expected " +
                             std::to_string(observation_size) + " and " + std::to_string(action_size) + ")");
  }
  return policy;
}

void ActorPolicy::Save(const std::string& path) const {
  BinaryWriter writer;
  writer.WriteFloats(action_bounds_.low().data(), action_bounds_.size());
  writer.WriteFloats(action_bounds_.high().data(), action_bounds_.size());
  actor_.WriteTo(&writer);
  metadata_.WriteTo(&writer);
  WriteCheckpointFile(path, CheckpointKind::kPolicy, writer.bytes(), "ActorPolicy::Save");
}

void ActorPolicy::CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action) {
  CalcAction(observation, action, &workspace_);
}

void ActorPolicy::CalcAction(const Eigen::Ref<const Eigen::VectorXd>& observation, Eigen::Ref<Eigen::VectorXd> action) {
  if (observation.size() != observation_size() || action.size() != action_size()) {
    throw std::invalid_argument("ActorPolicy::CalcAction: expected an observation of size " +
                                std::to_string(observation_size()) + " and an action of size " +
                                std::to_string(action_size()) + " (got " + std::to_string(observation.size()) +
                                " and " + std::to_string(action.size()) + ")");
  }
  observation_float_ = observation.cast<float>();
  CalcAction(observation_float_, action_float_, &workspace_);
  action = action_float_.cast<double>();
}

void ActorPolicy::CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action,
                             Mlp::Workspace* workspace) const {
  if (observation.size() != observation_size() || action.size() != action_size()) {
    throw std::invalid_argument("ActorPolicy::CalcAction: expected an observation of size " +
                                std::to_string(observation_size()) + " and an action of size " +
                                std::to_string(action_size()) + " (got " + std::to_string(observation.size()) +
                                " and " + std::to_string(action.size()) + ")");
  }
  action_bounds_.ScaleFromUnit(actor_.Forward(observation, workspace), action);
}

}  // namespace rcdpr::learning
