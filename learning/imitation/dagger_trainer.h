#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "learning/common/action_bounds.h"
#include "learning/common/best_actor.h"
#include "learning/common/checkpoint.h"
#include "learning/common/random_generator.h"
#include "learning/common/training_reports.h"
#include "learning/environments/environment.h"
#include "learning/imitation/dagger_config.h"
#include "learning/imitation/imitation_dataset.h"
#include "learning/imitation/imitation_environment.h"
#include "learning/imitation/imitation_loss.h"
#include "learning/networks/actor_policy.h"
#include "learning/networks/adam.h"
#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// One finished DAgger round: its teacher share, what it collected, the aggregated dataset, and the
// mean loss of its last training epoch.
struct DaggerRoundReport {
  int round = 0;  // 0-based index of the round that just ended
  double teacher_share = 0.0;
  int episodes = 0;      // collected this round
  int64_t samples = 0;   // collected this round
  int dataset_size = 0;  // after aggregation
  double training_loss = 0.0;
  double wall_time_s = 0.0;  // since the current Train call started
};

// Hooks called by DaggerTrainer::Train: after every collection episode, and after every round
// (trained and evaluated; a round boundary, where SaveCheckpoint captures a state that resumes
// exactly). on_round returns false to stop after it.
struct DaggerCallbacks {
  std::function<void(const EpisodeReport&)> on_episode;
  std::function<bool(const DaggerRoundReport&, const EvaluationReport&)> on_round;
};

struct DaggerSummary {
  int rounds_completed = 0;
  int episodes_completed = 0;
  int64_t env_steps = 0;
  double wall_time_s = 0.0;
  bool stopped_by_callback = false;
};

// DAgger (DaggerConfig): a student actor of the policy format (an Mlp ending in tanh onto the
// action bounds, so that its ActorPolicy deploys as any TD3 actor does) learns the teacher of an
// ImitationEnvironment by minimising the ImitationLoss's quadratic form over the aggregated
// dataset with Adam. Collection episode k is reset with seed EpisodeSeed(config.seed, k); in it the
// student acts deterministically (no exploration noise) and each step is the teacher's with the
// round's share, drawn from the run's mixing generator. The student is evaluated after every round
// on config.evaluation_seeds of the evaluation environment (the undiscounted return, as
// OffPolicyTrainer evaluates) and the best actor kept.
//
// Checkpoints hold everything that determines the continuation (student, Adam state, dataset,
// generators, counters, best actor, settings), so train(N rounds) + save + load + train(M) gives
// the same student bit for bit as train(N + M).
class DaggerTrainer {
 public:
  // The environments and the loss must outlive the trainer and agree on sizes and bounds.
  // Validates `config`.
  DaggerTrainer(ImitationEnvironment* environment, std::shared_ptr<const ImitationLoss> loss,
                const DaggerConfig& config, Environment* evaluation_environment);

  static uint64_t EpisodeSeed(uint64_t seed, int episode);
  // The teacher share and the learning rate of round `round`.
  double TeacherShare(int round) const;
  double LearningRate(int round) const;

  DaggerSummary Train(const DaggerCallbacks& callbacks = {});
  // Evaluates the current student (is_best left false); changes no training state.
  EvaluationReport Evaluate();

  // Writes a checkpoint (kind kImitation) atomically; valid between rounds.
  void SaveCheckpoint(const std::string& path, const CheckpointMetadata& metadata = {}) const;
  // Restores a checkpoint written by SaveCheckpoint and returns its metadata. It must match this
  // trainer: sizes, bounds, student shape, loss, every setting but `rounds`. Throws
  // std::runtime_error naming the file and the problem; on failure the trainer is unchanged.
  CheckpointMetadata LoadCheckpoint(const std::string& path);

  ActorPolicy MakePolicy(const CheckpointMetadata& metadata = {}) const;
  ActorPolicy MakeBestPolicy(const CheckpointMetadata& metadata = {}) const;

  const DaggerConfig& config() const { return config_; }
  const Mlp& student() const { return student_; }
  const ImitationDataset& dataset() const { return dataset_; }
  int rounds_completed() const { return rounds_completed_; }
  int episodes_completed() const { return episodes_completed_; }
  int64_t env_steps() const { return env_steps_; }
  bool has_best() const { return best_.has_best(); }
  double best_evaluation_return() const { return best_.best_return(); }

 private:
  // Collects one episode with teacher share `share` into the dataset; returns its report.
  EpisodeReport CollectEpisode(double share);
  // One pass over the dataset in shuffled minibatches; returns the mean minibatch loss.
  double TrainEpoch();
  ConfigFields SettingsFields() const;

  ImitationEnvironment* environment_;
  Environment* evaluation_environment_;
  std::shared_ptr<const ImitationLoss> loss_;
  DaggerConfig config_;
  ActionBounds bounds_;
  Mlp student_;
  Adam adam_;
  ImitationDataset dataset_;
  RandomGenerator mixing_;
  RandomGenerator shuffling_;

  int rounds_completed_ = 0;
  int episodes_completed_ = 0;
  int64_t env_steps_ = 0;
  BestActor best_;

  Mlp::Workspace batch_workspace_;
  Mlp::Workspace single_workspace_;
  std::vector<int> order_;
  Eigen::MatrixXf batch_observations_;
  Eigen::MatrixXf batch_targets_;
  Eigen::MatrixXf batch_actions_;
  Eigen::MatrixXf output_gradient_;
  // Collection and minibatch buffers, so that neither allocates per step or sample.
  Eigen::VectorXd state_;
  Eigen::VectorXf observation_;
  Eigen::VectorXf action_;
  Eigen::VectorXd action_double_;
  Eigen::VectorXf error_;
  Eigen::VectorXf weighted_error_;
  Eigen::MatrixXd metric_;
};

}  // namespace rcdpr::learning
