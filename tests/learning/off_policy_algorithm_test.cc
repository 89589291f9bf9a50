// The training loop drives any OffPolicyAlgorithm, not only TD3: a second algorithm is one class
// and its factory. The one here is deliberately simple and fully predictable, so that each duty of
// the loop can be checked against a count or a closed form: the warm-up's random actions, the
// updates per step, the critics-first start, an actor given to start from, the evaluations and the
// best actor, checkpoints of the algorithm's own state (and of the settings before a field was
// added), and the refusal of another algorithm's checkpoint.
#include "learning/off_policy/off_policy_algorithm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "learning/common/binary_writer.h"
#include "learning/common/checkpoint.h"
#include "learning/common/random_generator.h"
#include "learning/config/checkpoint_fields.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "tests/test_utilities/line_environment.h"
#include "tests/test_utilities/td3_training.h"

namespace rcdpr::learning {
namespace {

namespace fs = std::filesystem;
using test::LineEnv;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A linear tanh actor with no critic. Each update adds step_size * mean(reward of the minibatch)
// to every actor parameter (so the actor depends on the replayed data, hence on the replay's
// sampling); exploration adds a fixed 0.25 to the action; random actions are uniform.
class RewardDriftAlgorithm final : public OffPolicyAlgorithm {
 public:
  RewardDriftAlgorithm(int observation_size, const ActionBounds& bounds, double step_size, uint64_t seed)
      : bounds_(bounds),
        step_size_(step_size),
        actor_({observation_size, bounds.size()}, {Activation::kTanh}, RandomGenerator::DeriveSeed(seed, 1)),
        workspace_(actor_, 1),
        generator_(RandomGenerator::DeriveSeed(seed, 4)) {}

  static OffPolicyAlgorithmFactory Factory(double step_size) {
    return [step_size](int observation_size, const ActionBounds& bounds, const OffPolicyConfig& loop) {
      return std::make_unique<RewardDriftAlgorithm>(observation_size, bounds, step_size, loop.seed);
    };
  }

  int observation_size() const override { return actor_.input_size(); }
  const ActionBounds& action_bounds() const override { return bounds_; }
  double discount() const override { return 0.5; }
  ConfigFields HyperparameterFields() const override { return {{"step_size", internal::FormatField(step_size_)}}; }

  void CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action) override {
    bounds_.ScaleFromUnit(actor_.Forward(observation, &workspace_), action);
  }
  void CalcExplorationAction(const Eigen::Ref<const Eigen::VectorXf>& observation,
                             Eigen::Ref<Eigen::VectorXf> action) override {
    CalcAction(observation, action);
    action.array() += 0.25f;
    bounds_.Clip(action);
    ++exploration_actions;
  }
  void CalcRandomAction(Eigen::Ref<Eigen::VectorXf> action) override {
    for (int i = 0; i < action.size(); ++i) {
      action[i] = static_cast<float>(generator_.Uniform(bounds_.low()[i], bounds_.high()[i]));
    }
    ++random_actions;
  }

  OffPolicyUpdateResult Update(const ReplayBatch& batch) override {
    const float mean_reward = batch.reward.mean();
    actor_.mutable_parameters().array() += static_cast<float>(step_size_) * mean_reward;
    ++updates_;
    OffPolicyUpdateResult result;
    result.critic_loss = poison_loss_at_update == updates_ ? std::nanf("") : -mean_reward;
    return result;
  }
  OffPolicyUpdateResult UpdateCritics(const ReplayBatch& batch) override {
    ++updates_;
    ++critic_only_updates;
    OffPolicyUpdateResult result;
    result.critic_loss = -batch.reward.mean();
    return result;
  }
  int64_t num_updates() const override { return updates_; }

  const Mlp& actor() const override { return actor_; }
  std::string DescribeCriticShape() const override { return "no critic"; }
  void SetActor(const Mlp& actor) override { actor_.mutable_parameters() = actor.parameters(); }

  void WriteTo(BinaryWriter* writer) const override {
    actor_.WriteTo(writer);
    WriteRandomGenerator(generator_, writer);
    writer->WriteI64(updates_);
  }
  void ReadFrom(BinaryReader* reader) override {
    actor_.ReadParametersFrom(reader, "actor");
    ReadRandomGenerator(reader, "generator", &generator_);
    updates_ = reader->ReadI64("update count");
  }

  // Not state (not checkpointed): what this instance was asked to do.
  int random_actions = 0;
  int exploration_actions = 0;
  int critic_only_updates = 0;
  int64_t poison_loss_at_update = -1;

 private:
  ActionBounds bounds_;
  double step_size_;
  Mlp actor_;
  Mlp::Workspace workspace_;
  RandomGenerator generator_;
  int64_t updates_ = 0;
};

const RewardDriftAlgorithm& Drift(const OffPolicyTrainer& trainer) {
  return dynamic_cast<const RewardDriftAlgorithm&>(trainer.algorithm());
}

OffPolicyConfig Loop() {
  OffPolicyConfig loop;
  loop.batch_size = 8;
  loop.buffer_capacity = 500;
  loop.warmup_steps = 10;
  loop.episodes = 6;
  loop.updates_per_step = 3;
  loop.evaluation_period_steps = 20;
  loop.evaluation_seeds = {1, 2};
  loop.seed = 11;
  return loop;
}

TEST(OffPolicyAlgorithm, TheLoopDrivesASecondAlgorithmThroughWarmUpExplorationAndUpdates) {
  LineEnv env(4);  // 4 steps of |a| <= 1 stay inside |x| <= 5: no episode terminates
  OffPolicyTrainer trainer(&env, RewardDriftAlgorithm::Factory(0.01), Loop());
  const TrainingSummary summary = trainer.Train();
  EXPECT_EQ(summary.episodes_completed, 6);
  EXPECT_EQ(summary.env_steps, 24);
  EXPECT_EQ(Drift(trainer).random_actions, 10);
  EXPECT_EQ(Drift(trainer).exploration_actions, 14);
  EXPECT_EQ(trainer.algorithm().num_updates(), 3 * 14);
  EXPECT_EQ(trainer.replay_buffer().size(), 24);
}

TEST(OffPolicyAlgorithm, EvaluationsUseTheAlgorithmsActorAndDiscount) {
  LineEnv env(4);
  OffPolicyConfig loop = Loop();
  loop.warmup_steps = 1000;  // no updates: the actor stays as initialised
  OffPolicyTrainer trainer(&env, RewardDriftAlgorithm::Factory(0.01), loop);
  const EvaluationReport report = trainer.Evaluate();
  // By hand: the deterministic actor's rollout on the line, rewards -x^2, discount 0.5.
  RewardDriftAlgorithm algorithm(
      2, ActionBounds(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 1.0f)), 0.01, loop.seed);
  double x = 0.0, undiscounted = 0.0, discounted = 0.0, weight = 1.0;
  Eigen::VectorXf observation(2), action(1);
  for (int step = 0; step < 4; ++step) {
    observation << static_cast<float>(x), static_cast<float>(step);
    algorithm.CalcAction(observation, action);
    x += static_cast<double>(action[0]);
    undiscounted += -x * x;
    discounted += weight * -x * x;
    weight *= 0.5;
  }
  ASSERT_EQ(report.returns.size(), 2u);
  EXPECT_DOUBLE_EQ(report.returns[0], undiscounted);
  EXPECT_DOUBLE_EQ(report.discounted_returns[0], discounted);
}

TEST(OffPolicyAlgorithm, ACheckpointResumesTheAlgorithmsOwnStateExactly) {
  const fs::path directory = fs::temp_directory_path() / ("rcdpr_off_policy_algorithm_" + std::to_string(::getpid()));
  fs::create_directories(directory);
  const std::string path = (directory / "run.ckpt").string();
  LineEnv straight_env(4), first_env(4), second_env(4);
  OffPolicyTrainer straight(&straight_env, RewardDriftAlgorithm::Factory(0.01), Loop());
  straight.Train();
  OffPolicyConfig half = Loop();
  half.episodes = 3;
  OffPolicyTrainer first(&first_env, RewardDriftAlgorithm::Factory(0.01), half);
  first.Train();
  first.SaveCheckpoint(path);
  OffPolicyTrainer second(&second_env, RewardDriftAlgorithm::Factory(0.01), Loop());
  second.LoadCheckpoint(path);
  second.Train();
  EXPECT_EQ(second.algorithm().actor().parameters(), straight.algorithm().actor().parameters());
  EXPECT_EQ(second.algorithm().num_updates(), straight.algorithm().num_updates());
  EXPECT_EQ(second.MakeBestPolicy().actor().parameters(), straight.MakeBestPolicy().actor().parameters());
  EXPECT_EQ(OffPolicyTrainer::ReadCheckpointFields(path).front(),
            (std::pair<std::string, std::string>{"step_size", "0.01"}));

  // Another algorithm's trainer (TD3's settings, or another step size) refuses the file by name.
  OffPolicyTrainer other(&second_env, RewardDriftAlgorithm::Factory(0.02), Loop());
  EXPECT_THAT([&] { other.LoadCheckpoint(path); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("configuration differs from the trainer's: step_size (expected 0.02, got 0.01)")));
  fs::remove_all(directory);
}

TEST(OffPolicyAlgorithm, UpdatesUpToActorStartStepsLeaveTheActorToTheCritics) {
  LineEnv env(4);
  OffPolicyConfig loop = Loop();
  loop.warmup_steps = 0;  // the actor acts (with exploration) from the first step
  loop.actor_start_steps = 9;
  OffPolicyTrainer trainer(&env, RewardDriftAlgorithm::Factory(0.01), loop);
  const Eigen::VectorXf initial = trainer.algorithm().actor().parameters();
  OffPolicyCallbacks callbacks;
  callbacks.on_episode = [&](const EpisodeReport& episode) {
    // After 8 steps (2 episodes of 4) only the critics have learned; after 12 the actor has too.
    if (episode.episode == 1) {
      EXPECT_EQ(trainer.algorithm().actor().parameters(), initial);
    } else if (episode.episode == 2) {
      EXPECT_NE(trainer.algorithm().actor().parameters(), initial);
    }
    return true;
  };
  trainer.Train(callbacks);
  EXPECT_EQ(Drift(trainer).random_actions, 0);
  EXPECT_EQ(Drift(trainer).exploration_actions, 24);
  EXPECT_EQ(Drift(trainer).critic_only_updates, 3 * 9);
  EXPECT_EQ(trainer.algorithm().num_updates(), 3 * 24);
}

TEST(OffPolicyAlgorithm, StartFromMakesTheGivenActorTheOneToBeat) {
  LineEnv env(4);
  OffPolicyTrainer trainer(&env, RewardDriftAlgorithm::Factory(0.01), Loop());
  Mlp given = trainer.algorithm().actor();
  given.Initialize(5);
  trainer.StartFrom(given);
  EXPECT_EQ(trainer.algorithm().actor().parameters(), given.parameters());
  EXPECT_EQ(trainer.MakeBestPolicy().actor().parameters(), given.parameters());
  const EvaluationReport start = trainer.EvaluateAndKeepBest();
  EXPECT_TRUE(start.is_best);
  trainer.Train();
  EXPECT_GE(trainer.best_evaluation_return(), start.mean_return);
  EXPECT_THAT([&] { trainer.StartFrom(given); },
              ThrowsMessage<std::logic_error>(HasSubstr("OffPolicyTrainer::StartFrom: training has begun")));

  LineEnv other_env(4);
  OffPolicyTrainer fresh(&other_env, RewardDriftAlgorithm::Factory(0.01), Loop());
  const Mlp wider({2, 3, 1}, {Activation::kRelu, Activation::kTanh}, 1);
  EXPECT_THAT([&] { fresh.StartFrom(wider); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the actor is " + wider.DescribeShape())));
}

TEST(OffPolicyAlgorithm, ACheckpointWrittenBeforeActorStartStepsResumesWithItsDefault) {
  const fs::path directory = fs::temp_directory_path() / ("rcdpr_off_policy_legacy_" + std::to_string(::getpid()));
  fs::create_directories(directory);
  const std::string path = (directory / "run.ckpt").string();
  LineEnv env(4);
  OffPolicyConfig half = Loop();
  half.episodes = 3;
  OffPolicyTrainer first(&env, RewardDriftAlgorithm::Factory(0.01), half);
  first.Train();
  first.SaveCheckpoint(path);
  // The file as the trainer wrote it before the field existed: the same bytes without its entry.
  const ConfigFields fields = OffPolicyTrainer::ReadCheckpointFields(path);
  ConfigFields legacy;
  for (const auto& field : fields) {
    if (field.first != "actor_start_steps") legacy.push_back(field);
  }
  ASSERT_EQ(legacy.size() + 1, fields.size());
  BinaryWriter current_block, legacy_block;
  WriteConfigFields(fields, &current_block);
  WriteConfigFields(legacy, &legacy_block);
  std::string payload = ReadCheckpointFile(path, CheckpointKind::kTraining, "test");
  const size_t at = payload.find(current_block.bytes());
  ASSERT_NE(at, std::string::npos);
  payload.replace(at, current_block.bytes().size(), legacy_block.bytes());
  WriteCheckpointFile(path, CheckpointKind::kTraining, payload, "test");

  EXPECT_EQ(OffPolicyTrainer::ReadCheckpointFields(path), legacy);  // as stored
  LineEnv second_env(4);
  OffPolicyTrainer second(&second_env, RewardDriftAlgorithm::Factory(0.01), Loop());
  second.LoadCheckpoint(path);
  EXPECT_EQ(second.env_steps(), 12);
  OffPolicyConfig delayed = Loop();
  delayed.actor_start_steps = 5;
  OffPolicyTrainer other(&second_env, RewardDriftAlgorithm::Factory(0.01), delayed);
  EXPECT_THAT([&] { other.LoadCheckpoint(path); },
              ThrowsMessage<std::runtime_error>(HasSubstr("actor_start_steps (expected 5, got 0)")));
  fs::remove_all(directory);
}

TEST(OffPolicyAlgorithm, ANonFiniteLossOfAnyAlgorithmStopsTrainingNamingTheUpdate) {
  LineEnv env(4);
  OffPolicyTrainer trainer(&env, RewardDriftAlgorithm::Factory(0.01), Loop());
  const_cast<RewardDriftAlgorithm&>(Drift(trainer)).poison_loss_at_update = 7;
  EXPECT_THAT([&] { trainer.Train(); }, ThrowsMessage<std::runtime_error>(
                                            HasSubstr("non-finite loss at environment step 13 (episode 3, update 7: "
                                                      "critic loss nan")));
}

TEST(OffPolicyAlgorithm, AFactoryOfTheWrongSizesIsRejected) {
  LineEnv env(4);
  const OffPolicyAlgorithmFactory wrong = [](int, const ActionBounds& bounds, const OffPolicyConfig& loop) {
    return std::make_unique<RewardDriftAlgorithm>(5, bounds, 0.01, loop.seed);
  };
  EXPECT_THAT(
      [&] { OffPolicyTrainer trainer(&env, wrong, Loop()); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("made no algorithm of the environment's observation size")));
  EXPECT_THAT([&] { OffPolicyTrainer trainer(&env, nullptr, Loop()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no algorithm factory")));
}

}  // namespace
}  // namespace rcdpr::learning
