#include "learning/off_policy/off_policy_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/common/random_generator.h"
#include "learning/config/checkpoint_fields.h"
#include "learning/environments/policy_evaluation.h"

namespace rcdpr::learning {
namespace {

// Streams of RandomGenerator::DeriveSeed(config.seed, stream) used by the trainer (algorithms use
// 1-4: TD3's networks and noise).
constexpr uint64_t kReplayStream = 5;
constexpr uint64_t kEpisodeStream = 6;

// Configuration fields a resumed run may change.
bool IsRunLengthField(const std::string& name) { return name == "episodes" || name == "max_env_steps"; }

ActionBounds BoundsOf(const Environment& environment) {
  return ActionBounds(environment.action_low().cast<float>(), environment.action_high().cast<float>());
}

Environment* CheckedEnvironment(Environment* environment) {
  if (environment == nullptr) throw std::invalid_argument("OffPolicyTrainer::OffPolicyTrainer: environment is null");
  return environment;
}

const OffPolicyConfig& Validated(const OffPolicyConfig& config) {
  config.Validate();
  return config;
}

std::unique_ptr<OffPolicyAlgorithm> MakeAlgorithm(const OffPolicyAlgorithmFactory& make, const Environment& environment,
                                                  const OffPolicyConfig& config) {
  if (!make) throw std::invalid_argument("OffPolicyTrainer::OffPolicyTrainer: no algorithm factory");
  std::unique_ptr<OffPolicyAlgorithm> algorithm = make(environment.observation_size(), BoundsOf(environment), config);
  if (algorithm == nullptr || algorithm->observation_size() != environment.observation_size() ||
      algorithm->action_bounds().low() != BoundsOf(environment).low() ||
      algorithm->action_bounds().high() != BoundsOf(environment).high()) {
    throw std::invalid_argument(
        "OffPolicyTrainer::OffPolicyTrainer: the algorithm factory made no algorithm of the "
        "environment's observation size and action bounds");
  }
  return algorithm;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Describe(double value) { return std::to_string(value); }

// What the trainer writes before the configuration, so that a mismatched file is reported as such
// before anything else is compared.
void WriteShapes(const OffPolicyAlgorithm& algorithm, BinaryWriter* writer) {
  writer->WriteU64(static_cast<uint64_t>(algorithm.observation_size()));
  writer->WriteFloats(algorithm.action_bounds().low().data(), algorithm.action_size());
  writer->WriteFloats(algorithm.action_bounds().high().data(), algorithm.action_size());
  writer->WriteString(algorithm.actor().DescribeShape());
  writer->WriteString(algorithm.DescribeCriticShape());
}

void SkipShapes(BinaryReader* reader) {
  reader->ReadU64("observation size");
  reader->ReadFloatVector("action low");
  reader->ReadFloatVector("action high");
  reader->ReadString("actor shape");
  reader->ReadString("critic shape");
}

}  // namespace

OffPolicyTrainer::OffPolicyTrainer(Environment* environment, OffPolicyAlgorithmFactory make_algorithm,
                                   const OffPolicyConfig& config, Environment* evaluation_environment)
    : environment_(CheckedEnvironment(environment)),
      evaluation_environment_(evaluation_environment == nullptr ? environment : evaluation_environment),
      config_(Validated(config)),
      make_algorithm_(std::move(make_algorithm)),
      algorithm_(MakeAlgorithm(make_algorithm_, *environment, config)),
      replay_buffer_(environment->observation_size(), environment->action_size(), config.buffer_capacity,
                     RandomGenerator::DeriveSeed(config.seed, kReplayStream)),
      batch_(environment->observation_size(), environment->action_size(), config.batch_size),
      next_evaluation_step_(config.evaluation_period_steps),
      best_(algorithm_->actor().parameters()),
      observation_(Eigen::VectorXf::Zero(environment->observation_size())),
      next_observation_(Eigen::VectorXf::Zero(environment->observation_size())),
      action_(Eigen::VectorXf::Zero(environment->action_size())),
      action_double_(Eigen::VectorXd::Zero(environment->action_size())) {
  const Environment& evaluation = *evaluation_environment_;
  if (evaluation.observation_size() != environment->observation_size() ||
      evaluation.action_low() != environment->action_low() || evaluation.action_high() != environment->action_high()) {
    throw std::invalid_argument(
        "OffPolicyTrainer::OffPolicyTrainer: the evaluation environment differs from the training "
        "environment (expected the same observation size and action bounds)");
  }
}

uint64_t OffPolicyTrainer::EpisodeSeed(uint64_t seed, int episode) {
  return RandomGenerator::DeriveSeed(RandomGenerator::DeriveSeed(seed, kEpisodeStream), static_cast<uint64_t>(episode));
}

void OffPolicyTrainer::StartFrom(const Mlp& actor) {
  if (env_steps_ != 0 || episodes_completed_ != 0 || algorithm_->num_updates() != 0) {
    throw std::logic_error("OffPolicyTrainer::StartFrom: training has begun (" + std::to_string(env_steps_) +
                           " environment steps); an actor to start from is given before the first episode");
  }
  if (actor.DescribeShape() != algorithm_->actor().DescribeShape()) {
    throw std::invalid_argument("OffPolicyTrainer::StartFrom: the actor is " + actor.DescribeShape() + " (expected " +
                                algorithm_->actor().DescribeShape() + ")");
  }
  algorithm_->SetActor(actor);
  best_ = BestActor(algorithm_->actor().parameters());
}

bool OffPolicyTrainer::Finished() const {
  return episodes_completed_ >= config_.episodes || (config_.max_env_steps > 0 && env_steps_ >= config_.max_env_steps);
}

TrainingSummary OffPolicyTrainer::Train(const OffPolicyCallbacks& callbacks) {
  const auto start = std::chrono::steady_clock::now();
  TrainingSummary summary;
  while (!summary.stopped_by_callback) {
    // A due evaluation runs before the next episode, also right after LoadCheckpoint of a state
    // saved in on_episode just before it, so a resumed run evaluates exactly where the original did.
    if (config_.evaluation_period_steps > 0 && env_steps_ >= next_evaluation_step_) {
      next_evaluation_step_ = (env_steps_ / config_.evaluation_period_steps + 1) * config_.evaluation_period_steps;
      const EvaluationReport evaluation = EvaluateAndKeepBest();
      if (callbacks.on_evaluation && !callbacks.on_evaluation(evaluation)) summary.stopped_by_callback = true;
      continue;
    }
    if (Finished()) break;
    EpisodeReport episode = RunEpisode();
    episode.wall_time_s = SecondsSince(start);
    if (callbacks.on_episode && !callbacks.on_episode(episode)) summary.stopped_by_callback = true;
  }
  summary.episodes_completed = episodes_completed_;
  summary.env_steps = env_steps_;
  summary.wall_time_s = SecondsSince(start);
  return summary;
}

EpisodeReport OffPolicyTrainer::RunEpisode() {
  const auto start = std::chrono::steady_clock::now();
  EpisodeReport report;
  report.episode = episodes_completed_;
  report.warmup = true;
  const Eigen::VectorXd& first = environment_->Reset(EpisodeSeed(config_.seed, episodes_completed_));
  CheckFinite(first, 0.0, "after Reset, before");
  observation_ = first.cast<float>();
  while (true) {
    const bool warmup = env_steps_ < config_.warmup_steps;
    if (warmup) {
      algorithm_->CalcRandomAction(action_);
    } else {
      algorithm_->CalcExplorationAction(observation_, action_);
      report.warmup = false;
    }
    action_double_ = action_.cast<double>();
    const StepResult& step = environment_->Step(action_double_);
    ++env_steps_;
    ++report.episode_steps;
    CheckFinite(step.observation, step.reward, "at");
    next_observation_ = step.observation.cast<float>();
    replay_buffer_.Add(observation_, action_, static_cast<float>(step.reward), next_observation_, step.terminated);
    report.episode_return += step.reward;
    if (!warmup) {
      const bool train_actor = env_steps_ > config_.actor_start_steps;
      for (int u = 0; u < config_.updates_per_step; ++u) {
        replay_buffer_.Sample(&batch_);
        const OffPolicyUpdateResult result =
            train_actor ? algorithm_->Update(batch_) : algorithm_->UpdateCritics(batch_);
        const bool finite =
            std::isfinite(result.critic_loss) && (!result.actor_updated || std::isfinite(result.actor_loss));
        if (!finite) {
          throw std::runtime_error("OffPolicyTrainer::Train: non-finite loss at environment step " +
                                   std::to_string(env_steps_) + " (episode " + std::to_string(episodes_completed_) +
                                   ", update " + std::to_string(algorithm_->num_updates()) + ": critic loss " +
                                   Describe(result.critic_loss) + ", actor loss " +
                                   (result.actor_updated ? Describe(result.actor_loss) : std::string("not computed")) +
                                   ")");
        }
      }
    }
    observation_.swap(next_observation_);
    if (step.terminated || step.truncated || (config_.max_env_steps > 0 && env_steps_ >= config_.max_env_steps)) break;
  }
  ++episodes_completed_;
  report.env_steps = env_steps_;
  const double seconds = SecondsSince(start);
  report.steps_per_second = seconds > 0.0 ? report.episode_steps / seconds : 0.0;
  return report;
}

void OffPolicyTrainer::CheckFinite(const Eigen::VectorXd& observation, double reward, const char* when) const {
  for (Eigen::Index i = 0; i < observation.size(); ++i) {
    if (!std::isfinite(observation[i])) {
      throw std::runtime_error("OffPolicyTrainer::Train: non-finite observation " + std::string(when) +
                               " environment step " + std::to_string(env_steps_) + " (episode " +
                               std::to_string(episodes_completed_) + ", entry " + std::to_string(i) + " is " +
                               Describe(observation[i]) + ")");
    }
  }
  if (!std::isfinite(reward)) {
    throw std::runtime_error("OffPolicyTrainer::Train: non-finite reward at environment step " +
                             std::to_string(env_steps_) + " (episode " + std::to_string(episodes_completed_) +
                             ", got " + Describe(reward) + ")");
  }
}

EvaluationReport OffPolicyTrainer::EvaluateAndKeepBest() {
  EvaluationReport evaluation = Evaluate();
  best_.Offer(&evaluation, algorithm_->actor().parameters());
  return evaluation;
}

EvaluationReport OffPolicyTrainer::Evaluate() {
  OffPolicyAlgorithm* algorithm = algorithm_.get();
  EvaluationReport report = EvaluatePolicy(
      evaluation_environment_, config_.evaluation_seeds, algorithm->discount(),
      [algorithm](const Eigen::VectorXf& observation, Eigen::VectorXf* action) {
        algorithm->CalcAction(observation, *action);
      },
      "OffPolicyTrainer::Evaluate", " (after " + std::to_string(env_steps_) + " training steps)");
  report.env_steps = env_steps_;
  report.episodes_completed = episodes_completed_;
  return report;
}

void OffPolicyTrainer::SaveCheckpoint(const std::string& path, const CheckpointMetadata& metadata) const {
  BinaryWriter writer;
  WriteShapes(*algorithm_, &writer);
  WriteConfigFields(SettingsFields(), &writer);
  algorithm_->WriteTo(&writer);
  replay_buffer_.WriteTo(&writer);
  writer.WriteI64(env_steps_);
  writer.WriteI64(episodes_completed_);
  writer.WriteI64(next_evaluation_step_);
  best_.WriteTo(&writer);
  metadata.WriteTo(&writer);
  WriteCheckpointFile(path, CheckpointKind::kTraining, writer.bytes(), "OffPolicyTrainer::SaveCheckpoint");
}

ConfigFields OffPolicyTrainer::SettingsFields() const {
  ConfigFields fields = algorithm_->HyperparameterFields();
  const ConfigFields loop = config_.ToFields();
  fields.insert(fields.end(), loop.begin(), loop.end());
  return fields;
}

CheckpointMetadata OffPolicyTrainer::LoadCheckpoint(const std::string& path) {
  const std::string caller = "OffPolicyTrainer::LoadCheckpoint";
  BinaryReader reader(ReadCheckpointFile(path, CheckpointKind::kTraining, caller), caller + ": file '" + path + "'");

  const uint64_t observation_size = reader.ReadU64("observation size");
  const Eigen::VectorXf low = reader.ReadFloatVector("action low");
  const Eigen::VectorXf high = reader.ReadFloatVector("action high");
  const std::string actor_shape = reader.ReadString("actor shape");
  const std::string critic_shape = reader.ReadString("critic shape");
  const OffPolicyAlgorithm& own = *algorithm_;
  if (observation_size != static_cast<uint64_t>(own.observation_size()) || low.size() != own.action_size() ||
      high.size() != own.action_size() || actor_shape != own.actor().DescribeShape() ||
      critic_shape != own.DescribeCriticShape()) {
    reader.Fail("wrong shape: the checkpoint has observation size " + std::to_string(observation_size) +
                ", action bounds of sizes " + std::to_string(low.size()) + " and " + std::to_string(high.size()) +
                ", actor " + actor_shape + ", critics " + critic_shape + " (expected " +
                std::to_string(own.observation_size()) + ", " + std::to_string(own.action_size()) + ", actor " +
                own.actor().DescribeShape() + ", critics " + own.DescribeCriticShape() + ")");
  }
  if (low != own.action_bounds().low() || high != own.action_bounds().high()) {
    reader.Fail("the checkpoint's action bounds differ from the environment's");
  }

  ConfigFields stored_fields = ReadConfigFields(&reader);
  own.AddHyperparametersAddedLater(&stored_fields);
  OffPolicyConfig::AddFieldsAddedLater(&stored_fields);
  const std::string differences = DescribeFieldDifferences(stored_fields, SettingsFields(), IsRunLengthField);
  if (!differences.empty()) reader.Fail("configuration differs from the trainer's: " + differences);

  std::unique_ptr<OffPolicyAlgorithm> algorithm = make_algorithm_(own.observation_size(), own.action_bounds(), config_);
  algorithm->ReadFrom(&reader);
  ReplayBuffer replay_buffer(replay_buffer_.observation_size(), replay_buffer_.action_size(), replay_buffer_.capacity(),
                             0);
  replay_buffer.ReadFrom(&reader);
  const int64_t env_steps = reader.ReadI64("environment step count");
  const int64_t episodes_completed = reader.ReadI64("episode count");
  const int64_t next_evaluation_step = reader.ReadI64("next evaluation step");
  BestActor best = best_;
  best.ReadFrom(&reader);
  CheckpointMetadata metadata = CheckpointMetadata::ReadFrom(&reader);
  reader.ExpectEnd();
  if (env_steps < 0 || episodes_completed < 0 || episodes_completed > INT32_MAX || next_evaluation_step < 0) {
    reader.Fail("corrupt payload: negative or oversized counters");
  }

  algorithm_ = std::move(algorithm);
  replay_buffer_ = std::move(replay_buffer);
  env_steps_ = env_steps;
  episodes_completed_ = static_cast<int>(episodes_completed);
  next_evaluation_step_ = next_evaluation_step;
  best_ = std::move(best);
  return metadata;
}

ConfigFields OffPolicyTrainer::ReadCheckpointFields(const std::string& path) {
  const std::string caller = "OffPolicyTrainer::ReadCheckpointFields";
  BinaryReader reader(ReadCheckpointFile(path, CheckpointKind::kTraining, caller), caller + ": file '" + path + "'");
  SkipShapes(&reader);
  return ReadConfigFields(&reader);
}

ActorPolicy OffPolicyTrainer::MakePolicy(const CheckpointMetadata& metadata) const {
  return ActorPolicy(algorithm_->actor(), algorithm_->action_bounds(), metadata);
}

ActorPolicy OffPolicyTrainer::MakeBestPolicy(const CheckpointMetadata& metadata) const {
  if (!best_.has_best()) return MakePolicy(metadata);
  Mlp actor = algorithm_->actor();
  actor.mutable_parameters() = best_.parameters();
  return ActorPolicy(std::move(actor), algorithm_->action_bounds(), metadata);
}

}  // namespace rcdpr::learning
