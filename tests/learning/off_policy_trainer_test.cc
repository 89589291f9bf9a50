#include "learning/off_policy/off_policy_trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "learning/environments/pendulum_env.h"
#include "tests/test_utilities/allocation_counter.h"
#include "tests/test_utilities/line_environment.h"
#include "tests/test_utilities/td3_training.h"

namespace rcdpr::learning {
namespace {

using test::AllocationCounter;
using test::LineEnv;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace fs = std::filesystem;

// Small networks and batches so that hundreds of updates take milliseconds.
test::Td3Training SmallConfig() {
  test::Td3Training config;
  config.actor_hidden_sizes = {16, 16};
  config.critic_hidden_sizes = {16, 16};
  config.batch_size = 32;
  config.buffer_capacity = 2000;
  config.warmup_steps = 300;
  config.episodes = 4;
  config.evaluation_period_steps = 400;
  config.evaluation_seeds = {100, 101};
  config.seed = 7;
  return config;
}

TEST(OffPolicyTrainer, WarmupThenOneUpdatePerStep) {
  PendulumEnv env;
  test::Td3Training config = SmallConfig();
  config.episodes = 2;
  config.warmup_steps = 400;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  std::vector<EpisodeReport> episodes;
  trainer.Train({[&](const EpisodeReport& report) {
                   episodes.push_back(report);
                   return true;
                 },
                 nullptr});
  EXPECT_EQ(trainer.env_steps(), 400);
  EXPECT_EQ(test::Td3Of(trainer).num_critic_updates(), 0);
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_TRUE(episodes[1].warmup);

  test::Td3Training more = config;
  more.episodes = 3;
  more.updates_per_step = 2;
  OffPolicyTrainer longer = test::MakeTd3Trainer(&env, more);
  longer.Train();
  EXPECT_EQ(longer.env_steps(), 600);
  EXPECT_EQ(test::Td3Of(longer).num_critic_updates(), 400);
  EXPECT_EQ(test::Td3Of(longer).num_actor_updates(), 200);
}

TEST(OffPolicyTrainer, EpisodesUseDerivedSeedsAndReportProgress) {
  LineEnv env(10);
  test::Td3Training config = SmallConfig();
  config.warmup_steps = 20;
  config.episodes = 5;
  config.evaluation_period_steps = 0;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  std::vector<EpisodeReport> episodes;
  trainer.Train({[&](const EpisodeReport& report) {
                   episodes.push_back(report);
                   return true;
                 },
                 nullptr});
  ASSERT_EQ(env.seeds.size(), 5u);
  std::set<uint64_t> distinct(env.seeds.begin(), env.seeds.end());
  EXPECT_EQ(distinct.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(env.seeds[k], OffPolicyTrainer::EpisodeSeed(7, k));
    EXPECT_EQ(episodes[k].episode, k);
    EXPECT_EQ(episodes[k].episode_steps, 10);
    EXPECT_EQ(episodes[k].env_steps, 10 * (k + 1));
    EXPECT_EQ(episodes[k].warmup, k < 2);
    EXPECT_GT(episodes[k].steps_per_second, 0.0);
  }
  EXPECT_NE(OffPolicyTrainer::EpisodeSeed(7, 0), OffPolicyTrainer::EpisodeSeed(8, 0));
}

// Truncation bootstraps (not_done = 1), termination does not (not_done = 0).
TEST(OffPolicyTrainer, StoresNotDoneOnlyForTermination) {
  LineEnv truncating(6);
  test::Td3Training config = SmallConfig();
  config.episodes = 3;
  config.evaluation_period_steps = 0;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&truncating, config);
  trainer.Train();
  EXPECT_EQ(trainer.replay_buffer().size(), 18);
  EXPECT_EQ(trainer.replay_buffer().not_dones().leftCols(18).minCoeff(), 1.0f);

  LineEnv terminating(1000);
  terminating.drift = 1.5;  // x grows by 0.5 to 2.5 per step: past 5 within 11 steps
  OffPolicyTrainer other = test::MakeTd3Trainer(&terminating, config);
  other.Train();
  const ReplayBuffer& buffer = other.replay_buffer();
  int terminal = 0;
  for (int i = 0; i < buffer.size(); ++i) {
    const bool last = std::abs(buffer.next_observations()(0, i)) > 5.0f;
    EXPECT_EQ(buffer.not_dones()(0, i), last ? 0.0f : 1.0f) << i;
    terminal += last;
  }
  EXPECT_EQ(terminal, 3);
}

TEST(OffPolicyTrainer, StopsAtTheStepLimitAndOnCallbackRequest) {
  LineEnv env(10);
  test::Td3Training config = SmallConfig();
  config.max_env_steps = 25;
  config.episodes = 100;
  config.evaluation_period_steps = 0;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  const TrainingSummary summary = trainer.Train();
  EXPECT_EQ(summary.env_steps, 25);
  EXPECT_EQ(summary.episodes_completed, 3);  // the third one cut at its 5th step
  EXPECT_FALSE(summary.stopped_by_callback);

  OffPolicyTrainer stopped = test::MakeTd3Trainer(&env, SmallConfig());
  const TrainingSummary early =
      stopped.Train({[](const EpisodeReport& report) { return report.episode < 1; }, nullptr});
  EXPECT_TRUE(early.stopped_by_callback);
  EXPECT_EQ(early.episodes_completed, 2);
}

TEST(OffPolicyTrainer, EvaluatesPeriodicallyAndKeepsTheBestActor) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  std::vector<EvaluationReport> evaluations;
  std::vector<Eigen::VectorXf> best_actors;
  trainer.Train({nullptr, [&](const EvaluationReport& report) {
                   evaluations.push_back(report);
                   if (report.is_best) best_actors.push_back(test::Td3Of(trainer).actor().parameters());
                   return true;
                 }});
  ASSERT_EQ(evaluations.size(), 2u);  // after 400 and 800 steps
  EXPECT_EQ(evaluations[0].env_steps, 400);
  EXPECT_EQ(evaluations[1].env_steps, 800);
  ASSERT_EQ(evaluations[0].returns.size(), 2u);
  EXPECT_NEAR(evaluations[0].mean_return, 0.5 * (evaluations[0].returns[0] + evaluations[0].returns[1]), 1e-9);
  EXPECT_TRUE(evaluations[0].is_best);
  EXPECT_TRUE(trainer.has_best());
  EXPECT_EQ(trainer.best_evaluation_return(), std::max(evaluations[0].mean_return, evaluations[1].mean_return));
  EXPECT_EQ(trainer.MakeBestPolicy().actor().parameters(), best_actors.back());
  // Evaluation is deterministic and leaves the training state alone.
  const auto generator = test::Td3Of(trainer).generator().state();
  const EvaluationReport again = trainer.Evaluate();
  EXPECT_EQ(again.returns, trainer.Evaluate().returns);
  EXPECT_EQ(test::Td3Of(trainer).generator().state(), generator);
  EXPECT_EQ(again.mean_return, evaluations[1].mean_return);
}

// Rewards 1, 2, 3 whatever the actions; truncated after three steps.
class CountingRewardEnv final : public Environment {
 public:
  CountingRewardEnv() : Environment(1, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)) {}

 private:
  void DoReset(uint64_t, Eigen::Ref<Eigen::VectorXd> observation) override {
    step_ = 0;
    observation.setZero();
  }
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>&, StepResult* result) override {
    ++step_;
    result->observation.setConstant(step_);
    result->reward = step_;
    result->terminated = false;
    result->truncated = step_ == 3;
  }
  int step_ = 0;
};

TEST(OffPolicyTrainer, EvaluationsReportTheDiscountedReturnToo) {
  CountingRewardEnv env;
  test::Td3Training config = SmallConfig();
  config.discount = 0.5;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  const EvaluationReport report = trainer.Evaluate();
  ASSERT_EQ(report.discounted_returns.size(), 2u);
  EXPECT_EQ(report.returns[0], 6.0);              // 1 + 2 + 3
  EXPECT_EQ(report.discounted_returns[0], 2.75);  // 1 + 0.5 * 2 + 0.25 * 3
  EXPECT_EQ(report.mean_discounted_return, 2.75);
}

TEST(OffPolicyTrainer, AFinalEvaluationCanBecomeTheBest) {
  PendulumEnv env;
  test::Td3Training config = SmallConfig();
  config.evaluation_period_steps = 0;  // no periodic evaluations: the first one is the best so far
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  trainer.Train();
  ASSERT_FALSE(trainer.has_best());
  const EvaluationReport first = trainer.EvaluateAndKeepBest();
  EXPECT_TRUE(first.is_best);
  EXPECT_TRUE(trainer.has_best());
  EXPECT_EQ(trainer.best_evaluation_return(), first.mean_return);
  EXPECT_EQ(trainer.MakeBestPolicy().actor().parameters(), test::Td3Of(trainer).actor().parameters());
  // The same actor again is not better than itself.
  EXPECT_FALSE(trainer.EvaluateAndKeepBest().is_best);
  // Evaluate alone never changes the best.
  const double best_before = trainer.best_evaluation_return();
  trainer.Evaluate();
  EXPECT_EQ(trainer.best_evaluation_return(), best_before);
}

// train(N + M) == train(N), save, load into a fresh trainer, train(M): bit for bit.
TEST(OffPolicyTrainer, ResumedTrainingIsBitIdentical) {
  const fs::path path = fs::temp_directory_path() / ("rcdpr_resume_test_" + std::to_string(::getpid()) + ".ckpt");
  PendulumEnv straight_env;
  OffPolicyTrainer straight = test::MakeTd3Trainer(&straight_env, SmallConfig());
  straight.Train();

  PendulumEnv first_env;
  OffPolicyTrainer first = test::MakeTd3Trainer(&first_env, SmallConfig());
  first.Train({[&](const EpisodeReport& report) {
                 if (report.episode == 1) first.SaveCheckpoint(path.string());
                 return report.episode < 1;
               },
               nullptr});
  ASSERT_EQ(first.episodes_completed(), 2);

  PendulumEnv second_env;
  OffPolicyTrainer second = test::MakeTd3Trainer(&second_env, SmallConfig());
  second.LoadCheckpoint(path.string());
  second.Train();
  fs::remove(path);

  EXPECT_EQ(second.env_steps(), straight.env_steps());
  EXPECT_EQ(test::Td3Of(second).actor().parameters(), test::Td3Of(straight).actor().parameters());
  EXPECT_EQ(test::Td3Of(second).critic1().parameters(), test::Td3Of(straight).critic1().parameters());
  EXPECT_EQ(test::Td3Of(second).critic2().parameters(), test::Td3Of(straight).critic2().parameters());
  EXPECT_EQ(test::Td3Of(second).target_actor().parameters(), test::Td3Of(straight).target_actor().parameters());
  EXPECT_EQ(test::Td3Of(second).target_critic1().parameters(), test::Td3Of(straight).target_critic1().parameters());
  EXPECT_EQ(second.replay_buffer().observations(), straight.replay_buffer().observations());
  EXPECT_EQ(second.best_evaluation_return(), straight.best_evaluation_return());
  EXPECT_EQ(second.MakeBestPolicy().actor().parameters(), straight.MakeBestPolicy().actor().parameters());
}

TEST(OffPolicyTrainer, NonFiniteValuesStopTrainingNamingStepAndQuantity) {
  test::Td3Training config = SmallConfig();
  config.warmup_steps = 5;
  config.evaluation_period_steps = 0;
  {
    LineEnv env(10);
    env.poison_step = 7;
    OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
    EXPECT_THAT([&] { trainer.Train(); },
                ThrowsMessage<std::runtime_error>(HasSubstr(
                    "OffPolicyTrainer::Train: non-finite reward at environment step 7 (episode 0, got nan)")));
  }
  {
    LineEnv env(10);
    env.poison_step = 13;
    env.poison_observation = true;
    env.poison_value = std::numeric_limits<double>::infinity();
    OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
    EXPECT_THAT([&] { trainer.Train(); },
                ThrowsMessage<std::runtime_error>(
                    HasSubstr("non-finite observation at environment step 13 (episode 1, entry 1 is inf)")));
  }
  {
    // Finite in float, but its square overflows: the critic loss becomes infinite.
    LineEnv env(10);
    env.poison_step = 3;
    env.poison_value = -3e38;
    OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
    EXPECT_THAT([&] { trainer.Train(); },
                ThrowsMessage<std::runtime_error>(HasSubstr("non-finite loss at environment step")));
  }
}

TEST(OffPolicyTrainer, RejectsMismatchedEvaluationEnvironment) {
  PendulumEnv pendulum;
  LineEnv line(5);
  EXPECT_THAT([&] { test::MakeTd3Trainer(&pendulum, SmallConfig(), &line); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the evaluation environment differs")));
  EXPECT_THAT([] { test::MakeTd3Trainer(nullptr, SmallConfig()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("environment is null")));
}

// Once running, training episodes (acting, stepping, storing, sampling, updating) allocate nothing.
TEST(OffPolicyTrainer, SteadyStateTrainingAllocatesNothing) {
  PendulumEnv env;
  test::Td3Training config = SmallConfig();
  config.evaluation_period_steps = 0;
  config.warmup_steps = 200;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, config);
  std::unique_ptr<AllocationCounter> counter;
  int64_t allocations = -1;
  trainer.Train({[&](const EpisodeReport& report) {
                   if (report.episode == 1) counter = std::make_unique<AllocationCounter>();
                   if (report.episode == 3) {
                     allocations = counter->count();
                     counter.reset();
                   }
                   return true;
                 },
                 nullptr});
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace rcdpr::learning
