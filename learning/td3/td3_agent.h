#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "learning/common/action_bounds.h"
#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/common/random_generator.h"
#include "learning/networks/adam.h"
#include "learning/networks/mlp.h"
#include "learning/off_policy/off_policy_algorithm.h"
#include "learning/replay/replay_buffer.h"
#include "learning/td3/td3_config.h"

namespace rcdpr::learning {

// Twin Delayed DDPG (Fujimoto, van Hoof and Meger 2018), following the authors' reference TD3.py:
// an actor pi, two critics Q1 and Q2 and their three target copies (the six networks of the paper's
// Section V-A), each network with its own Adam optimiser (Adam is element-wise, so two optimisers on
// the critics equal the reference's single optimiser on both).
//
// One Update on a minibatch (s, a, r, s', not_done) of size B:
//   eps ~ N(0, 1),  a' = clip(pi'(s') + clip(policy_noise h eps, -noise_clip h, noise_clip h), low, high)
//   y = r + discount * not_done * min(Q1'(s', a'), Q2'(s', a'))                  (clipped double-Q)
//   critic loss = mean((Q1(s, a) - y)^2) + mean((Q2(s, a) - y)^2), one Adam step on each critic;
//   every policy_delay-th call (the 2nd, 4th, ... for delay 2) also: actor loss = -mean(Q1(s, pi(s)))
//   with the just-updated critic, one Adam step on the actor, then the Polyak update
//   target <- tau * online + (1 - tau) * target of all three targets. With anchor_alpha > 0 the
//   actor loss is TD3+BC's with the actor it started from as the behaviour (Td3Config::anchor_alpha).
// h is the action half-range; the actor output is center + h * tanh(.), so with bounds
// [-max_action, max_action] this is the reference's max_action * tanh and max_action-scaled noise.
//
// All buffers are sized at construction for the batch size and single-sample inference;
// Update, CalcAction, CalcExplorationAction and CalcRandomAction allocate nothing. Update runs with
// denormal floats flushed to zero (internal::ScopedFlushDenormals: no effect on the result beyond
// values below 1e-38, ~10% faster); acting does not.
//
// As an OffPolicyAlgorithm its update result's actor_loss is -mean(Q1(s, pi(s))); its critic shape
// is the critics'.
class Td3Agent final : public OffPolicyAlgorithm {
 public:
  // Validates `config`. The networks and the noise are seeded from seeds derived from `seed`; the
  // workspaces are sized for minibatches of `batch_size`.
  Td3Agent(int observation_size, const ActionBounds& action_bounds, const Td3Config& config, uint64_t seed,
           int batch_size);

  // The factory OffPolicyTrainer makes a Td3Agent with: the loop's seed and batch size.
  static OffPolicyAlgorithmFactory Factory(const Td3Config& config);

  const Td3Config& config() const { return config_; }
  int batch_size() const { return batch_size_; }
  int observation_size() const override { return actor_.input_size(); }
  const ActionBounds& action_bounds() const override { return action_bounds_; }
  double discount() const override { return config_.discount; }
  ConfigFields HyperparameterFields() const override { return config_.ToFields(); }
  void AddHyperparametersAddedLater(ConfigFields* stored) const override { Td3Config::AddFieldsAddedLater(stored); }

  // The deterministic policy pi(s) for one observation.
  void CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action) override;
  // Gaussian exploration: clip(pi(s) + N(0, (exploration_noise h)^2), low, high), noise from the
  // agent's generator.
  void CalcExplorationAction(const Eigen::Ref<const Eigen::VectorXf>& observation,
                             Eigen::Ref<Eigen::VectorXf> action) override;
  // Uniform on [low, high] (warm-up steps), from the agent's generator.
  void CalcRandomAction(Eigen::Ref<Eigen::VectorXf> action) override;

  // One TD3 training step on `batch` (batch_size transitions), drawing the target smoothing noise
  // from the agent's generator.
  OffPolicyUpdateResult Update(const ReplayBatch& batch) override;
  // Update without the actor's step: the critics' step and, every policy_delay-th call, the Polyak
  // update of the critics' targets (the actor's target stays with the actor).
  OffPolicyUpdateResult UpdateCritics(const ReplayBatch& batch) override;
  int64_t num_updates() const override { return num_critic_updates_; }

  // The clipped double-Q target y (1 x B) for `batch`, with the target smoothing noise given as
  // standard normal draws `standard_normal` (action_size x B) instead of drawn; Update uses this.
  void CalcCriticTarget(const ReplayBatch& batch, const Eigen::Ref<const Eigen::MatrixXf>& standard_normal,
                        Eigen::Ref<Eigen::MatrixXf> target);

  const Mlp& actor() const override { return actor_; }
  std::string DescribeCriticShape() const override { return critic1_.DescribeShape(); }
  void SetActor(const Mlp& actor) override;
  const Mlp& critic1() const { return critic1_; }
  const Mlp& critic2() const { return critic2_; }
  const Mlp& target_actor() const { return target_actor_; }
  const Mlp& target_critic1() const { return target_critic1_; }
  const Mlp& target_critic2() const { return target_critic2_; }
  const Mlp& anchor_actor() const { return anchor_actor_; }
  // For tests and tools that set weights by hand; shapes must not change.
  Mlp& mutable_actor() { return actor_; }
  Mlp& mutable_critic1() { return critic1_; }
  Mlp& mutable_critic2() { return critic2_; }
  Mlp& mutable_target_actor() { return target_actor_; }
  Mlp& mutable_target_critic1() { return target_critic1_; }
  Mlp& mutable_target_critic2() { return target_critic2_; }
  const Adam& actor_optimizer() const { return actor_optimizer_; }
  const Adam& critic1_optimizer() const { return critic1_optimizer_; }
  const Adam& critic2_optimizer() const { return critic2_optimizer_; }
  const RandomGenerator& generator() const { return generator_; }
  int64_t num_critic_updates() const { return num_critic_updates_; }
  int64_t num_actor_updates() const { return num_actor_updates_; }

  // Writes sizes, bounds, the six networks (and the anchor when anchored), the three optimisers,
  // the generator and the counters.
  void WriteTo(BinaryWriter* writer) const override;
  // Restores an agent written by WriteTo; fails with "wrong shape" unless the observation size,
  // action bounds and network shapes equal this agent's.
  void ReadFrom(BinaryReader* reader) override;

 private:
  // Update (train_actor) or UpdateCritics.
  OffPolicyUpdateResult Step(const ReplayBatch& batch, bool train_actor);
  void SoftUpdate(const Mlp& online, Mlp* target) const;

  Td3Config config_;
  int batch_size_;
  ActionBounds action_bounds_;
  Mlp actor_;
  Mlp critic1_;
  Mlp critic2_;
  Mlp target_actor_;
  Mlp target_critic1_;
  Mlp target_critic2_;
  Mlp anchor_actor_;  // the actor to stay near when config_.anchor_alpha > 0 (SetActor's)
  Adam actor_optimizer_;
  Adam critic1_optimizer_;
  Adam critic2_optimizer_;
  RandomGenerator generator_;
  int64_t num_critic_updates_ = 0;
  int64_t num_actor_updates_ = 0;

  // Batch workspaces (batch_size_) and the single-sample inference workspace.
  Mlp::Workspace actor_workspace_;
  Mlp::Workspace critic1_workspace_;
  Mlp::Workspace critic2_workspace_;
  Mlp::Workspace target_actor_workspace_;
  Mlp::Workspace target_critic1_workspace_;
  Mlp::Workspace target_critic2_workspace_;
  Mlp::Workspace inference_workspace_;
  Mlp::Workspace anchor_workspace_;        // batch_size_ when anchored
  Eigen::MatrixXf critic_input_;           // [s; a] or [s; pi(s)]
  Eigen::MatrixXf target_critic_input_;    // [s'; a']
  Eigen::MatrixXf noise_;                  // standard normal draws, action_size x B
  Eigen::MatrixXf critic_target_;          // y, 1 x B
  Eigen::MatrixXf q_gradient_;             // d loss / d Q, 1 x B
  Eigen::MatrixXf actor_output_gradient_;  // d loss / d tanh output, action_size x B
  Eigen::VectorXf noise_sample_;           // one exploration noise draw
};

}  // namespace rcdpr::learning
