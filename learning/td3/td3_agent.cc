#include "learning/td3/td3_agent.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/common/scoped_flush_denormals.h"

namespace rcdpr::learning {
namespace {

// Streams of RandomGenerator::DeriveSeed(seed, stream) used by the agent.
constexpr uint64_t kActorInitStream = 1;
constexpr uint64_t kCritic1InitStream = 2;
constexpr uint64_t kCritic2InitStream = 3;
constexpr uint64_t kNoiseStream = 4;

const Td3Config& Validated(const Td3Config& config) {
  config.Validate();
  return config;
}

int CheckedBatchSize(int batch_size) {
  if (batch_size < 1) {
    throw std::invalid_argument("Td3Agent::Td3Agent: batch size must be positive (got " + std::to_string(batch_size) +
                                ")");
  }
  return batch_size;
}

std::vector<int> LayerSizes(int input_size, const std::vector<int>& hidden_sizes, int output_size) {
  std::vector<int> sizes{input_size};
  sizes.insert(sizes.end(), hidden_sizes.begin(), hidden_sizes.end());
  sizes.push_back(output_size);
  return sizes;
}

std::vector<Activation> Activations(size_t num_hidden, Activation hidden, Activation output) {
  std::vector<Activation> activations(num_hidden, hidden);
  activations.push_back(output);
  return activations;
}

Mlp MakeActor(int observation_size, int action_size, const Td3Config& config, uint64_t seed) {
  if (observation_size <= 0) {
    throw std::invalid_argument("Td3Agent::Td3Agent: observation size must be positive (got " +
                                std::to_string(observation_size) + ")");
  }
  return Mlp(LayerSizes(observation_size, config.actor_hidden_sizes, action_size),
             Activations(config.actor_hidden_sizes.size(), config.actor_hidden_activation, Activation::kTanh),
             RandomGenerator::DeriveSeed(seed, kActorInitStream));
}

Mlp MakeCritic(int observation_size, int action_size, const Td3Config& config, uint64_t seed, uint64_t stream) {
  return Mlp(LayerSizes(observation_size + action_size, config.critic_hidden_sizes, 1),
             Activations(config.critic_hidden_sizes.size(), config.critic_hidden_activation, Activation::kIdentity),
             RandomGenerator::DeriveSeed(seed, stream));
}

Adam::Options AdamOptions(const Td3Config& config, double learning_rate) {
  return {learning_rate, config.adam_beta1, config.adam_beta2, config.adam_epsilon};
}

}  // namespace

Td3Agent::Td3Agent(int observation_size, const ActionBounds& action_bounds, const Td3Config& config, uint64_t seed,
                   int batch_size)
    : config_(Validated(config)),
      batch_size_(CheckedBatchSize(batch_size)),
      action_bounds_(action_bounds),
      actor_(MakeActor(observation_size, action_bounds.size(), config, seed)),
      critic1_(MakeCritic(observation_size, action_bounds.size(), config, seed, kCritic1InitStream)),
      critic2_(MakeCritic(observation_size, action_bounds.size(), config, seed, kCritic2InitStream)),
      target_actor_(actor_),
      target_critic1_(critic1_),
      target_critic2_(critic2_),
      anchor_actor_(actor_),
      actor_optimizer_(actor_.num_parameters(), AdamOptions(config, config.actor_learning_rate)),
      critic1_optimizer_(critic1_.num_parameters(), AdamOptions(config, config.critic_learning_rate)),
      critic2_optimizer_(critic2_.num_parameters(), AdamOptions(config, config.critic_learning_rate)),
      generator_(RandomGenerator::DeriveSeed(seed, kNoiseStream)),
      actor_workspace_(actor_, batch_size),
      critic1_workspace_(critic1_, batch_size),
      critic2_workspace_(critic2_, batch_size),
      target_actor_workspace_(actor_, batch_size),
      target_critic1_workspace_(critic1_, batch_size),
      target_critic2_workspace_(critic2_, batch_size),
      inference_workspace_(actor_, 1),
      anchor_workspace_(actor_, config.anchor_alpha > 0.0 ? batch_size : 1),
      critic_input_(Eigen::MatrixXf::Zero(critic1_.input_size(), batch_size)),
      target_critic_input_(Eigen::MatrixXf::Zero(critic1_.input_size(), batch_size)),
      noise_(Eigen::MatrixXf::Zero(action_bounds.size(), batch_size)),
      critic_target_(Eigen::MatrixXf::Zero(1, batch_size)),
      q_gradient_(Eigen::MatrixXf::Zero(1, batch_size)),
      actor_output_gradient_(Eigen::MatrixXf::Zero(action_bounds.size(), batch_size)),
      noise_sample_(Eigen::VectorXf::Zero(action_bounds.size())) {}

OffPolicyAlgorithmFactory Td3Agent::Factory(const Td3Config& config) {
  config.Validate();
  return [config](int observation_size, const ActionBounds& action_bounds, const OffPolicyConfig& loop) {
    return std::make_unique<Td3Agent>(observation_size, action_bounds, config, loop.seed, loop.batch_size);
  };
}

void Td3Agent::CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action) {
  if (observation.size() != observation_size() || action.size() != action_size()) {
    throw std::invalid_argument("Td3Agent::CalcAction: expected an observation of size " +
                                std::to_string(observation_size()) + " and an action of size " +
                                std::to_string(action_size()) + " (got " + std::to_string(observation.size()) +
                                " and " + std::to_string(action.size()) + ")");
  }
  action_bounds_.ScaleFromUnit(actor_.Forward(observation, &inference_workspace_), action);
}

void Td3Agent::CalcExplorationAction(const Eigen::Ref<const Eigen::VectorXf>& observation,
                                     Eigen::Ref<Eigen::VectorXf> action) {
  CalcAction(observation, action);
  generator_.FillNormal(noise_sample_.data(), action_size());
  action += static_cast<float>(config_.exploration_noise) * action_bounds_.half_range().cwiseProduct(noise_sample_);
  action_bounds_.Clip(action);
}

void Td3Agent::CalcRandomAction(Eigen::Ref<Eigen::VectorXf> action) {
  if (action.size() != action_size()) {
    throw std::invalid_argument("Td3Agent::CalcRandomAction: action has size " + std::to_string(action.size()) +
                                " (expected " + std::to_string(action_size()) + ")");
  }
  for (int i = 0; i < action_size(); ++i) {
    action[i] = static_cast<float>(generator_.Uniform(action_bounds_.low()[i], action_bounds_.high()[i]));
  }
}

void Td3Agent::CalcCriticTarget(const ReplayBatch& batch, const Eigen::Ref<const Eigen::MatrixXf>& standard_normal,
                                Eigen::Ref<Eigen::MatrixXf> target) {
  const int b = batch_size_;
  if (batch.batch_size() != b || batch.observation.rows() != observation_size() ||
      batch.action.rows() != action_size()) {
    throw std::invalid_argument("Td3Agent::CalcCriticTarget: batch has " + std::to_string(batch.batch_size()) +
                                " transitions of observation size " + std::to_string(batch.observation.rows()) +
                                " and action size " + std::to_string(batch.action.rows()) + " (expected " +
                                std::to_string(b) + ", " + std::to_string(observation_size()) + ", " +
                                std::to_string(action_size()) + ")");
  }
  if (standard_normal.rows() != action_size() || standard_normal.cols() != b || target.rows() != 1 ||
      target.cols() != b) {
    throw std::invalid_argument("Td3Agent::CalcCriticTarget: noise must be " + std::to_string(action_size()) + "x" +
                                std::to_string(b) + " and target 1x" + std::to_string(b) + " (got " +
                                std::to_string(standard_normal.rows()) + "x" + std::to_string(standard_normal.cols()) +
                                " and " + std::to_string(target.rows()) + "x" + std::to_string(target.cols()) + ")");
  }
  const int n = observation_size();
  const int m = action_size();
  target_critic_input_.topRows(n) = batch.next_observation;
  auto next_action = target_critic_input_.bottomRows(m);
  action_bounds_.ScaleFromUnit(target_actor_.Forward(batch.next_observation, &target_actor_workspace_), next_action);
  const auto noise_scale = static_cast<float>(config_.policy_noise);
  const auto noise_clip = static_cast<float>(config_.noise_clip);
  for (int i = 0; i < m; ++i) {
    const float h = action_bounds_.half_range()[i];
    next_action.row(i).array() +=
        (noise_scale * h * standard_normal.row(i).array()).max(-noise_clip * h).min(noise_clip * h);
  }
  action_bounds_.Clip(next_action);
  const Eigen::MatrixXf& q1 = target_critic1_.Forward(target_critic_input_, &target_critic1_workspace_);
  const Eigen::MatrixXf& q2 = target_critic2_.Forward(target_critic_input_, &target_critic2_workspace_);
  const auto discount = static_cast<float>(config_.discount);
  target.array() = batch.reward.array() + discount * batch.not_done.array() * q1.array().min(q2.array());
}

OffPolicyUpdateResult Td3Agent::Update(const ReplayBatch& batch) { return Step(batch, true); }

OffPolicyUpdateResult Td3Agent::UpdateCritics(const ReplayBatch& batch) { return Step(batch, false); }

OffPolicyUpdateResult Td3Agent::Step(const ReplayBatch& batch, bool train_actor) {
  const internal::ScopedFlushDenormals flush_denormals;
  const int b = batch_size_;
  generator_.FillNormal(noise_.data(), b * action_size());
  CalcCriticTarget(batch, noise_, critic_target_);
  ++num_critic_updates_;

  OffPolicyUpdateResult result;
  const int n = observation_size();
  const int m = action_size();
  critic_input_.topRows(n) = batch.observation;
  critic_input_.bottomRows(m) = batch.action;
  const float mse_scale = 2.0f / static_cast<float>(b);
  const auto update_critic = [&](Mlp* critic, Mlp::Workspace* workspace, Adam* optimizer) {
    const Eigen::MatrixXf& q = critic->Forward(critic_input_, workspace);
    q_gradient_ = q - critic_target_;
    const float loss = q_gradient_.squaredNorm() / static_cast<float>(b);
    q_gradient_ *= mse_scale;
    critic->Backward(q_gradient_, workspace, Mlp::Gradients::kParameters);
    optimizer->Step(critic->mutable_parameters(), critic->gradient());
    return loss;
  };
  result.critic_loss = update_critic(&critic1_, &critic1_workspace_, &critic1_optimizer_) +
                       update_critic(&critic2_, &critic2_workspace_, &critic2_optimizer_);

  if (num_critic_updates_ % config_.policy_delay != 0) return result;
  if (train_actor) {
    // critic_input_ still holds s on top; replace a by pi(s).
    auto policy_action = critic_input_.bottomRows(m);
    const Eigen::MatrixXf& unit_action = actor_.Forward(batch.observation, &actor_workspace_);
    action_bounds_.ScaleFromUnit(unit_action, policy_action);
    const Eigen::MatrixXf& q = critic1_.Forward(critic_input_, &critic1_workspace_);
    const bool anchored = config_.anchor_alpha > 0.0;
    // TD3+BC's lambda = alpha / mean|Q|, a constant of the gradient; 1 without the anchor.
    const float q_weight =
        anchored ? static_cast<float>(config_.anchor_alpha) / std::max(q.cwiseAbs().mean(), 1e-12f) : 1.0f;
    result.actor_loss = -q_weight * q.mean();
    result.actor_updated = true;
    q_gradient_.setConstant(-q_weight / static_cast<float>(b));
    critic1_.Backward(q_gradient_, &critic1_workspace_, Mlp::Gradients::kInput);
    actor_output_gradient_ =
        critic1_workspace_.input_gradient().bottomRows(m).array().colwise() * action_bounds_.half_range().array();
    if (anchored) {
      const Eigen::MatrixXf& anchor = anchor_actor_.Forward(batch.observation, &anchor_workspace_);
      result.actor_loss += (unit_action - anchor).colwise().squaredNorm().mean();
      actor_output_gradient_ += (2.0f / static_cast<float>(b)) * (unit_action - anchor);
    }
    actor_.Backward(actor_output_gradient_, &actor_workspace_, Mlp::Gradients::kParameters);
    actor_optimizer_.Step(actor_.mutable_parameters(), actor_.gradient());
    SoftUpdate(actor_, &target_actor_);
    ++num_actor_updates_;
  }
  SoftUpdate(critic1_, &target_critic1_);
  SoftUpdate(critic2_, &target_critic2_);
  return result;
}

void Td3Agent::SetActor(const Mlp& actor) {
  if (actor.DescribeShape() != actor_.DescribeShape()) {
    throw std::invalid_argument("Td3Agent::SetActor: the actor is " + actor.DescribeShape() + " (expected " +
                                actor_.DescribeShape() + ")");
  }
  actor_.mutable_parameters() = actor.parameters();
  target_actor_.mutable_parameters() = actor.parameters();
  anchor_actor_.mutable_parameters() = actor.parameters();
}

void Td3Agent::SoftUpdate(const Mlp& online, Mlp* target) const {
  const auto tau = static_cast<float>(config_.tau);
  const auto keep = static_cast<float>(1.0 - config_.tau);
  target->mutable_parameters() = tau * online.parameters() + keep * target->parameters();
}

void Td3Agent::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(static_cast<uint64_t>(observation_size()));
  writer->WriteFloats(action_bounds_.low().data(), action_size());
  writer->WriteFloats(action_bounds_.high().data(), action_size());
  actor_.WriteTo(writer);
  critic1_.WriteTo(writer);
  critic2_.WriteTo(writer);
  target_actor_.WriteTo(writer);
  target_critic1_.WriteTo(writer);
  target_critic2_.WriteTo(writer);
  // Only an anchored agent has one (so the checkpoints of plain TD3 read as before it existed).
  if (config_.anchor_alpha > 0.0) anchor_actor_.WriteTo(writer);
  actor_optimizer_.WriteTo(writer);
  critic1_optimizer_.WriteTo(writer);
  critic2_optimizer_.WriteTo(writer);
  WriteRandomGenerator(generator_, writer);
  writer->WriteI64(num_critic_updates_);
  writer->WriteI64(num_actor_updates_);
}

void Td3Agent::ReadFrom(BinaryReader* reader) {
  const uint64_t stored_observation_size = reader->ReadU64("observation size");
  if (stored_observation_size != static_cast<uint64_t>(observation_size())) {
    reader->Fail("wrong shape: observation size " + std::to_string(stored_observation_size) + " (expected " +
                 std::to_string(observation_size()) + ")");
  }
  const Eigen::VectorXf low = reader->ReadFloatVector("action low");
  const Eigen::VectorXf high = reader->ReadFloatVector("action high");
  if (low.size() != action_size() || high.size() != action_size()) {
    reader->Fail("wrong shape: action size " + std::to_string(low.size()) + " (expected " +
                 std::to_string(action_size()) + ")");
  }
  if (low != action_bounds_.low() || high != action_bounds_.high()) {
    reader->Fail("action bounds differ from the agent's");
  }
  actor_.ReadParametersFrom(reader, "actor");
  critic1_.ReadParametersFrom(reader, "critic 1");
  critic2_.ReadParametersFrom(reader, "critic 2");
  target_actor_.ReadParametersFrom(reader, "target actor");
  target_critic1_.ReadParametersFrom(reader, "target critic 1");
  target_critic2_.ReadParametersFrom(reader, "target critic 2");
  if (config_.anchor_alpha > 0.0) anchor_actor_.ReadParametersFrom(reader, "anchor actor");
  actor_optimizer_.ReadFrom(reader, "actor optimizer");
  critic1_optimizer_.ReadFrom(reader, "critic 1 optimizer");
  critic2_optimizer_.ReadFrom(reader, "critic 2 optimizer");
  ReadRandomGenerator(reader, "agent generator", &generator_);
  num_critic_updates_ = reader->ReadI64("critic update count");
  num_actor_updates_ = reader->ReadI64("actor update count");
  if (num_critic_updates_ < 0 || num_actor_updates_ < 0) reader->Fail("corrupt payload: negative update counts");
}

}  // namespace rcdpr::learning
