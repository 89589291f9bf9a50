#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "learning/common/action_bounds.h"
#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/config/config_fields.h"
#include "learning/networks/mlp.h"
#include "learning/off_policy/off_policy_config.h"
#include "learning/replay/replay_buffer.h"

namespace rcdpr::learning {

// What one gradient update of an off-policy algorithm did, for the loop's finiteness check.
struct OffPolicyUpdateResult {
  float critic_loss = 0.0f;
  bool actor_updated = false;
  float actor_loss = 0.0f;  // meaningful when actor_updated
};

// An off-policy actor-critic algorithm, as the training loop (OffPolicyTrainer) drives it: it acts
// (deterministically, with exploration noise, uniformly at random for the warm-up), learns from
// replayed minibatches, and writes and reads its whole state for checkpoints. Its deterministic
// actor is an Mlp with a tanh output layer, scaled to the action bounds (what an ActorPolicy file
// holds). TD3 (learning/td3) is one; a new algorithm is one such class and its factory.
// CalcAction, CalcExplorationAction, CalcRandomAction and Update must not allocate.
class OffPolicyAlgorithm {
 public:
  virtual ~OffPolicyAlgorithm() = default;

  virtual int observation_size() const = 0;
  virtual const ActionBounds& action_bounds() const = 0;
  int action_size() const { return action_bounds().size(); }
  // The discount of the returns its critics estimate (the loop reports evaluations' discounted
  // returns with it).
  virtual double discount() const = 0;
  // The algorithm's hyperparameters, exact (written before the loop's in checkpoints, which
  // resume only into the same settings).
  virtual ConfigFields HyperparameterFields() const = 0;
  // Adds to `stored` (a checkpoint's hyperparameters) those it lacks because they were added to
  // the algorithm after it was written, at their defaults (none by default).
  virtual void AddHyperparametersAddedLater(ConfigFields* /*stored*/) const {}

  virtual void CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action) = 0;
  virtual void CalcExplorationAction(const Eigen::Ref<const Eigen::VectorXf>& observation,
                                     Eigen::Ref<Eigen::VectorXf> action) = 0;
  virtual void CalcRandomAction(Eigen::Ref<Eigen::VectorXf> action) = 0;

  // One training step on a minibatch of the loop's batch size.
  virtual OffPolicyUpdateResult Update(const ReplayBatch& batch) = 0;
  // The same step for the critics alone: the actor (and its target) stay as they are, so the
  // critics learn that actor's values (actor_updated is false).
  virtual OffPolicyUpdateResult UpdateCritics(const ReplayBatch& batch) = 0;
  // Update calls so far (restored from checkpoints).
  virtual int64_t num_updates() const = 0;

  // The deterministic actor (unit-range tanh output) and its shape; the critics' shape, for the
  // checkpoint's shape check.
  virtual const Mlp& actor() const = 0;
  virtual std::string DescribeCriticShape() const = 0;
  // Makes `actor` (of the actor's shape, else std::invalid_argument naming both) the actor and
  // its target, e.g. an actor trained elsewhere to start from; the critics, the optimisers' state and
  // the counters stay.
  virtual void SetActor(const Mlp& actor) = 0;

  virtual void WriteTo(BinaryWriter* writer) const = 0;
  // Restores a state written by WriteTo; fails with "wrong shape" unless sizes, bounds and
  // network shapes equal this algorithm's.
  virtual void ReadFrom(BinaryReader* reader) = 0;
};

// Makes a freshly initialised algorithm for an environment's observation size and action bounds
// and a loop's settings (its seed and batch size): what OffPolicyTrainer builds its algorithm
// with, and again to read a checkpoint into.
using OffPolicyAlgorithmFactory = std::function<std::unique_ptr<OffPolicyAlgorithm>(
    int observation_size, const ActionBounds& action_bounds, const OffPolicyConfig& loop)>;

}  // namespace rcdpr::learning
