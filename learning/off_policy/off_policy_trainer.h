#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/common/best_actor.h"
#include "learning/common/checkpoint.h"
#include "learning/common/training_reports.h"
#include "learning/environments/environment.h"
#include "learning/networks/actor_policy.h"
#include "learning/off_policy/off_policy_algorithm.h"
#include "learning/off_policy/off_policy_config.h"
#include "learning/replay/replay_buffer.h"

namespace rcdpr::learning {

// Hooks called by OffPolicyTrainer::Train; each returns false to stop training after it. Both run
// at an episode boundary, where SaveCheckpoint captures a state that resumes exactly.
struct OffPolicyCallbacks {
  std::function<bool(const EpisodeReport&)> on_episode;
  std::function<bool(const EvaluationReport&)> on_evaluation;
};

struct TrainingSummary {
  int episodes_completed = 0;
  int64_t env_steps = 0;
  double wall_time_s = 0.0;
  bool stopped_by_callback = false;
};

// The off-policy training loop of the TD3 authors' main.py over any Environment and any
// OffPolicyAlgorithm (TD3 for the pendulum's known answer and the four rCDPR agents of Table I):
//   - episode k is reset with seed EpisodeSeed(config.seed, k);
//   - the first config.warmup_steps environment steps take uniformly random actions and do no
//     updates; afterwards actions are the algorithm's exploration and each step is followed by
//     config.updates_per_step Update calls on minibatches from the replay buffer (UpdateCritics
//     calls up to environment step config.actor_start_steps);
//   - transitions store not_done = 0 only for a true termination (a truncation bootstraps);
//   - after the episode that reaches each multiple of config.evaluation_period_steps, the noise-free
//     actor is evaluated on config.evaluation_seeds; the best actor so far is kept;
//   - a non-finite observation, reward or loss stops training with std::runtime_error naming the
//     environment step and the quantity.
// Training ends after config.episodes episodes or config.max_env_steps steps (the episode in which
// the step limit is reached ends there). Calling Train again continues where it stopped (after a
// callback stopped it, or after LoadCheckpoint into a trainer configured with larger limits).
//
// Checkpoints hold everything that determines the continuation (the algorithm's state, the replay
// buffer, generators, counters, best actor, the algorithm's and the loop's settings), so train(N) +
// save + load + train(M) gives bit-identical networks to train(N + M). Environments must be fully
// determined by Reset(seed). Training episodes allocate nothing once running (an evaluation
// allocates its report).
class OffPolicyTrainer {
 public:
  // `environment` (and `evaluation_environment`, which defaults to `environment`) must outlive the
  // trainer; both must have the same sizes and bounds. Validates `config`; `make_algorithm` builds
  // the algorithm for the environment's sizes (and validates its own settings).
  OffPolicyTrainer(Environment* environment, OffPolicyAlgorithmFactory make_algorithm, const OffPolicyConfig& config,
                   Environment* evaluation_environment = nullptr);

  // Seed of training episode `episode` of a run seeded with `seed`.
  static uint64_t EpisodeSeed(uint64_t seed, int episode);

  TrainingSummary Train(const OffPolicyCallbacks& callbacks = {});

  // Fine-tuning: before the first episode (else std::logic_error), makes `actor` (of the
  // algorithm's actor shape, else std::invalid_argument) the algorithm's actor and the best actor
  // so far, not yet evaluated: the first EvaluateAndKeepBest then makes it the actor to beat, so
  // that the best actor's held-out return is never below the start's. Checkpoints hold the result
  // like any other state.
  void StartFrom(const Mlp& actor);

  // Evaluates the current noise-free actor on config.evaluation_seeds (is_best is left false). Does
  // not change the training state.
  EvaluationReport Evaluate();
  // Evaluate, and keep the current actor as the best one when its mean return is the best so far
  // (then is_best is set), as the periodic evaluations of Train do: e.g. for a last evaluation at
  // the end of training.
  EvaluationReport EvaluateAndKeepBest();

  // Writes a training checkpoint atomically; valid between episodes (in particular in a callback).
  void SaveCheckpoint(const std::string& path, const CheckpointMetadata& metadata = {}) const;
  // Restores a checkpoint written by SaveCheckpoint and returns its metadata. The file must match
  // this trainer: observation size, action bounds and network shapes ("wrong shape" otherwise) and
  // every setting of the algorithm and of the loop except the run length (episodes,
  // max_env_steps), which keeps this trainer's values so that a run can be extended; a setting
  // added after the file was written counts as its default. Throws
  // std::runtime_error naming the file and the problem; on failure the trainer is unchanged.
  CheckpointMetadata LoadCheckpoint(const std::string& path);
  // The settings stored in a training checkpoint, as stored: the algorithm's hyperparameters, then
  // the loop's (OffPolicyConfig) fields (a file written before a field existed lacks it;
  // LoadCheckpoint takes it at its default).
  static ConfigFields ReadCheckpointFields(const std::string& path);

  // The current actor, and the actor of the best evaluation so far (the current one if none yet).
  ActorPolicy MakePolicy(const CheckpointMetadata& metadata = {}) const;
  ActorPolicy MakeBestPolicy(const CheckpointMetadata& metadata = {}) const;

  const OffPolicyConfig& config() const { return config_; }
  const OffPolicyAlgorithm& algorithm() const { return *algorithm_; }
  const ReplayBuffer& replay_buffer() const { return replay_buffer_; }
  int64_t env_steps() const { return env_steps_; }
  int episodes_completed() const { return episodes_completed_; }
  bool has_best() const { return best_.has_best(); }
  double best_evaluation_return() const { return best_.best_return(); }

 private:
  // Runs one training episode; returns its report.
  EpisodeReport RunEpisode();
  bool Finished() const;
  void CheckFinite(const Eigen::VectorXd& observation, double reward, const char* when) const;

  // The algorithm's and the loop's settings, as checkpoints hold them.
  ConfigFields SettingsFields() const;

  Environment* environment_;
  Environment* evaluation_environment_;
  OffPolicyConfig config_;
  OffPolicyAlgorithmFactory make_algorithm_;
  std::unique_ptr<OffPolicyAlgorithm> algorithm_;
  ReplayBuffer replay_buffer_;
  ReplayBatch batch_;

  int64_t env_steps_ = 0;
  int episodes_completed_ = 0;
  int64_t next_evaluation_step_ = 0;
  BestActor best_;

  Eigen::VectorXf observation_;
  Eigen::VectorXf next_observation_;
  Eigen::VectorXf action_;
  Eigen::VectorXd action_double_;
};

}  // namespace rcdpr::learning
