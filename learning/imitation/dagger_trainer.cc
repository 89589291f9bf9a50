#include "learning/imitation/dagger_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/config/checkpoint_fields.h"
#include "learning/environments/policy_evaluation.h"

namespace rcdpr::learning {
namespace {

// Streams of RandomGenerator::DeriveSeed(config.seed, stream).
constexpr uint64_t kStudentStream = 1;
constexpr uint64_t kMixingStream = 2;
constexpr uint64_t kShuffleStream = 3;
constexpr uint64_t kEpisodeStream = 4;

const DaggerConfig& Validated(const DaggerConfig& config) {
  config.Validate();
  return config;
}

ImitationEnvironment* Checked(ImitationEnvironment* environment, Environment* evaluation,
                              const std::shared_ptr<const ImitationLoss>& loss) {
  if (environment == nullptr || evaluation == nullptr || loss == nullptr) {
    throw std::invalid_argument("DaggerTrainer: the environments and the loss must not be null");
  }
  if (evaluation->observation_size() != environment->observation_size() ||
      evaluation->action_low() != environment->action_low() ||
      evaluation->action_high() != environment->action_high()) {
    throw std::invalid_argument(
        "DaggerTrainer: the evaluation environment differs from the imitation environment (expected the same "
        "observation size and action bounds)");
  }
  return environment;
}

Mlp MakeStudent(int observation_size, int action_size, const DaggerConfig& config) {
  std::vector<int> sizes{observation_size};
  sizes.insert(sizes.end(), config.hidden_sizes.begin(), config.hidden_sizes.end());
  sizes.push_back(action_size);
  std::vector<Activation> activations(config.hidden_sizes.size(), config.hidden_activation);
  activations.push_back(Activation::kTanh);
  return Mlp(sizes, activations, RandomGenerator::DeriveSeed(config.seed, kStudentStream));
}

Adam::Options AdamOptionsOf(const DaggerConfig& config) {
  Adam::Options options;
  options.learning_rate = config.learning_rate;
  options.beta1 = config.adam_beta1;
  options.beta2 = config.adam_beta2;
  options.epsilon = config.adam_epsilon;
  return options;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

DaggerTrainer::DaggerTrainer(ImitationEnvironment* environment, std::shared_ptr<const ImitationLoss> loss,
                             const DaggerConfig& config, Environment* evaluation_environment)
    : environment_(Checked(environment, evaluation_environment, loss)),
      evaluation_environment_(evaluation_environment),
      loss_(std::move(loss)),
      config_(Validated(config)),
      bounds_(environment->action_low().cast<float>(), environment->action_high().cast<float>()),
      student_(MakeStudent(environment->observation_size(), environment->action_size(), config)),
      adam_(student_.num_parameters(), AdamOptionsOf(config)),
      dataset_(environment->observation_size(), environment->action_size(), config.max_samples),
      mixing_(RandomGenerator::DeriveSeed(config.seed, kMixingStream)),
      shuffling_(RandomGenerator::DeriveSeed(config.seed, kShuffleStream)),
      best_(student_.parameters()),
      batch_workspace_(student_, config.batch_size),
      single_workspace_(student_, 1),
      batch_observations_(environment->observation_size(), config.batch_size),
      batch_targets_(environment->action_size(), config.batch_size),
      batch_actions_(environment->action_size(), config.batch_size),
      output_gradient_(environment->action_size(), config.batch_size),
      observation_(environment->observation_size()),
      action_(environment->action_size()),
      action_double_(Eigen::VectorXd::Zero(environment->action_size())),
      error_(environment->action_size()),
      weighted_error_(environment->action_size()),
      metric_(environment->action_size(), environment->action_size()) {}

uint64_t DaggerTrainer::EpisodeSeed(uint64_t seed, int episode) {
  return RandomGenerator::DeriveSeed(RandomGenerator::DeriveSeed(seed, kEpisodeStream), static_cast<uint64_t>(episode));
}

double DaggerTrainer::LearningRate(int round) const {
  return config_.learning_rate * std::pow(config_.learning_rate_decay, round);
}

double DaggerTrainer::TeacherShare(int round) const {
  return config_.first_teacher_share * std::pow(config_.teacher_share_decay, round);
}

EpisodeReport DaggerTrainer::CollectEpisode(double share) {
  const auto start = std::chrono::steady_clock::now();
  EpisodeReport report;
  report.episode = episodes_completed_;
  state_ = environment_->Reset(EpisodeSeed(config_.seed, episodes_completed_));
  while (true) {
    // The student acts only where the teacher does not (a step the teacher drives ignores the action).
    const bool teacher_acts = mixing_.Uniform() < share;
    if (!teacher_acts) {
      observation_ = state_.cast<float>();
      bounds_.ScaleFromUnit(student_.Forward(observation_, &single_workspace_), action_);
      action_double_ = action_.cast<double>();
    }
    const ImitationStep& step = environment_->Step(action_double_, teacher_acts);
    if (!step.observation.allFinite() || !step.teacher_action.allFinite()) {
      throw std::runtime_error("DaggerTrainer::Train: non-finite observation or teacher action at environment step " +
                               std::to_string(env_steps_) + " (episode " + std::to_string(episodes_completed_) + ")");
    }
    loss_->CalcMetric(state_, metric_);
    dataset_.Add(state_, step.teacher_action, metric_);
    ++env_steps_;
    ++report.episode_steps;
    report.episode_return += step.reward;
    if (step.terminated || step.truncated) break;
    state_ = step.observation;
  }
  ++episodes_completed_;
  report.env_steps = env_steps_;
  const double seconds = SecondsSince(start);
  report.steps_per_second = seconds > 0.0 ? report.episode_steps / seconds : 0.0;
  report.warmup = share >= 1.0;
  return report;
}

double DaggerTrainer::TrainEpoch() {
  const int size = dataset_.size();
  const int batch = config_.batch_size;
  order_.resize(size);
  for (int i = 0; i < size; ++i) order_[i] = i;
  for (int i = size - 1; i > 0; --i)
    std::swap(order_[i], order_[shuffling_.UniformIndex(static_cast<uint32_t>(i + 1))]);
  double loss_sum = 0.0;
  int batches = 0;
  for (int first = 0; first + batch <= size; first += batch, ++batches) {
    for (int j = 0; j < batch; ++j) {
      batch_observations_.col(j) = dataset_.observation(order_[first + j]);
      batch_targets_.col(j) = dataset_.action(order_[first + j]);
    }
    const Eigen::MatrixXf& unit = student_.Forward(batch_observations_, &batch_workspace_);
    bounds_.ScaleFromUnit(unit, batch_actions_);
    double loss = 0.0;
    for (int j = 0; j < batch; ++j) {
      error_ = batch_actions_.col(j) - batch_targets_.col(j);
      weighted_error_.noalias() = dataset_.metric(order_[first + j]) * error_;
      loss += error_.dot(weighted_error_);
      // d(loss)/d(unit) = half_range .* 2 W (a - a*) / batch.
      output_gradient_.col(j) = (2.0f / batch) * bounds_.half_range().cwiseProduct(weighted_error_);
    }
    student_.Backward(output_gradient_, &batch_workspace_);
    adam_.Step(student_.mutable_parameters(), student_.gradient());
    loss_sum += loss / batch;
  }
  return batches > 0 ? loss_sum / batches : 0.0;
}

DaggerSummary DaggerTrainer::Train(const DaggerCallbacks& callbacks) {
  const auto start = std::chrono::steady_clock::now();
  DaggerSummary summary;
  while (rounds_completed_ < config_.rounds && !summary.stopped_by_callback) {
    DaggerRoundReport round;
    round.round = rounds_completed_;
    round.teacher_share = TeacherShare(rounds_completed_);
    const int64_t steps_before = env_steps_;
    for (int e = 0; e < config_.episodes_per_round; ++e) {
      EpisodeReport episode = CollectEpisode(round.teacher_share);
      episode.wall_time_s = SecondsSince(start);
      if (callbacks.on_episode) callbacks.on_episode(episode);
    }
    round.episodes = config_.episodes_per_round;
    round.samples = env_steps_ - steps_before;
    round.dataset_size = dataset_.size();
    if (dataset_.size() < config_.batch_size) {
      throw std::runtime_error("DaggerTrainer::Train: round " + std::to_string(round.round) + " left " +
                               std::to_string(dataset_.size()) + " samples, fewer than one minibatch of " +
                               std::to_string(config_.batch_size) + " (collect more episodes per round)");
    }
    adam_.set_learning_rate(LearningRate(rounds_completed_));
    for (int epoch = 0; epoch < config_.epochs_per_round; ++epoch) round.training_loss = TrainEpoch();
    if (!std::isfinite(round.training_loss)) {
      throw std::runtime_error("DaggerTrainer::Train: non-finite training loss in round " +
                               std::to_string(round.round));
    }
    ++rounds_completed_;
    EvaluationReport evaluation = Evaluate();
    best_.Offer(&evaluation, student_.parameters());
    round.wall_time_s = SecondsSince(start);
    if (callbacks.on_round && !callbacks.on_round(round, evaluation)) summary.stopped_by_callback = true;
  }
  summary.rounds_completed = rounds_completed_;
  summary.episodes_completed = episodes_completed_;
  summary.env_steps = env_steps_;
  summary.wall_time_s = SecondsSince(start);
  return summary;
}

EvaluationReport DaggerTrainer::Evaluate() {
  EvaluationReport report = EvaluatePolicy(
      evaluation_environment_, config_.evaluation_seeds, 1.0,
      [this](const Eigen::VectorXf& observation, Eigen::VectorXf* action) {
        bounds_.ScaleFromUnit(student_.Forward(observation, &single_workspace_), *action);
      },
      "DaggerTrainer::Evaluate", "");
  report.env_steps = env_steps_;
  report.episodes_completed = episodes_completed_;
  return report;
}

ConfigFields DaggerTrainer::SettingsFields() const {
  ConfigFields fields = config_.ToFields();
  fields.emplace_back("loss", loss_->name());
  return fields;
}

void DaggerTrainer::SaveCheckpoint(const std::string& path, const CheckpointMetadata& metadata) const {
  BinaryWriter writer;
  writer.WriteU64(static_cast<uint64_t>(student_.input_size()));
  writer.WriteFloats(bounds_.low().data(), bounds_.size());
  writer.WriteFloats(bounds_.high().data(), bounds_.size());
  WriteConfigFields(SettingsFields(), &writer);
  writer.WriteI64(rounds_completed_);
  writer.WriteI64(episodes_completed_);
  writer.WriteI64(env_steps_);
  student_.WriteTo(&writer);
  adam_.WriteTo(&writer);
  dataset_.WriteTo(&writer);
  WriteRandomGenerator(mixing_, &writer);
  WriteRandomGenerator(shuffling_, &writer);
  best_.WriteTo(&writer);
  metadata.WriteTo(&writer);
  WriteCheckpointFile(path, CheckpointKind::kImitation, writer.bytes(), "DaggerTrainer::SaveCheckpoint");
}

CheckpointMetadata DaggerTrainer::LoadCheckpoint(const std::string& path) {
  const std::string caller = "DaggerTrainer::LoadCheckpoint";
  BinaryReader reader(ReadCheckpointFile(path, CheckpointKind::kImitation, caller), caller + ": file '" + path + "'");
  const uint64_t observation_size = reader.ReadU64("observation size");
  const Eigen::VectorXf low = reader.ReadFloatVector("action low");
  const Eigen::VectorXf high = reader.ReadFloatVector("action high");
  if (observation_size != static_cast<uint64_t>(student_.input_size()) || low.size() != bounds_.size() ||
      high.size() != bounds_.size()) {
    reader.Fail("wrong shape: the checkpoint has observation size " + std::to_string(observation_size) +
                " and action bounds of sizes " + std::to_string(low.size()) + " and " + std::to_string(high.size()) +
                " (expected " + std::to_string(student_.input_size()) + " and " + std::to_string(bounds_.size()) + ")");
  }
  if (low != bounds_.low() || high != bounds_.high()) {
    reader.Fail("the checkpoint's action bounds differ from the environment's");
  }
  const std::string differences = DescribeFieldDifferences(ReadConfigFields(&reader), SettingsFields(),
                                                           [](const std::string& name) { return name == "rounds"; });
  if (!differences.empty()) reader.Fail("configuration differs from the trainer's: " + differences);
  const int64_t rounds = reader.ReadI64("round count");
  const int64_t episodes = reader.ReadI64("episode count");
  const int64_t env_steps = reader.ReadI64("environment step count");
  if (rounds < 0 || rounds > INT32_MAX || episodes < 0 || episodes > INT32_MAX || env_steps < 0) {
    reader.Fail("corrupt payload: negative or oversized counters");
  }
  Mlp student = student_;
  student.ReadParametersFrom(&reader, "student");
  Adam adam = adam_;
  // The optimizer was saved at the learning rate of the last round it trained.
  adam.set_learning_rate(LearningRate(std::max<int>(0, static_cast<int>(rounds) - 1)));
  adam.ReadFrom(&reader, "student optimizer");
  ImitationDataset dataset(dataset_.observation_size(), dataset_.action_size(), dataset_.capacity());
  dataset.ReadFrom(&reader);
  RandomGenerator mixing, shuffling;
  ReadRandomGenerator(&reader, "mixing generator", &mixing);
  ReadRandomGenerator(&reader, "shuffle generator", &shuffling);
  BestActor best = best_;
  best.ReadFrom(&reader);
  CheckpointMetadata metadata = CheckpointMetadata::ReadFrom(&reader);
  reader.ExpectEnd();
  student_ = std::move(student);
  adam_ = std::move(adam);
  dataset_ = std::move(dataset);
  mixing_ = mixing;
  shuffling_ = shuffling;
  rounds_completed_ = static_cast<int>(rounds);
  episodes_completed_ = static_cast<int>(episodes);
  env_steps_ = env_steps;
  best_ = std::move(best);
  return metadata;
}

ActorPolicy DaggerTrainer::MakePolicy(const CheckpointMetadata& metadata) const {
  return ActorPolicy(student_, bounds_, metadata);
}

ActorPolicy DaggerTrainer::MakeBestPolicy(const CheckpointMetadata& metadata) const {
  if (!best_.has_best()) return MakePolicy(metadata);
  Mlp student = student_;
  student.mutable_parameters() = best_.parameters();
  return ActorPolicy(std::move(student), bounds_, metadata);
}

}  // namespace rcdpr::learning
