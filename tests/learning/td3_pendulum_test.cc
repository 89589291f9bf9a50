#include <gtest/gtest.h>

#include "learning/environments/pendulum_env.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "learning/td3/td3_config.h"
#include "tests/test_utilities/td3_training.h"

namespace rcdpr::learning {
namespace {

// End-to-end TD3 on Gym's Pendulum-v1, a shortened version of examples/pendulum_td3 (which runs
// the full 20,000-step known-answer check on 3 seeds with the reference hyperparameters, bar -250).
// Here: 64-64 networks, batch 32, learning rate 1e-3, 1,000 warm-up steps, 9,000 steps in all,
// evaluations of 5 noise-free episodes every 1,000 steps; the best mean evaluation return must
// exceed -600 (an untrained policy scores about -1,200 to -1,500, a swing-up policy about -150 on
// these start states). With this setting 64 of 64 seeds passed (worst -181; at 8,000 steps 2 of
// 48 missed), so the bar holds with a wide margin whatever the rounding of the build; the run
// takes under a second in Release and about a minute under the sanitizers.
TEST(SlowTd3Pendulum, ReachesMinus600Within9000Steps) {
  test::Td3Training config;
  config.actor_hidden_sizes = {64, 64};
  config.critic_hidden_sizes = {64, 64};
  config.batch_size = 32;
  config.actor_learning_rate = 1e-3;
  config.critic_learning_rate = 1e-3;
  config.warmup_steps = 1000;
  config.max_env_steps = 9000;
  config.episodes = 45;
  config.evaluation_period_steps = 1000;
  config.evaluation_seeds = {1000, 1001, 1002, 1003, 1004};
  config.seed = 0;
  PendulumEnv environment;
  PendulumEnv evaluation_environment;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&environment, config, &evaluation_environment);
  trainer.Train();
  ASSERT_TRUE(trainer.has_best());
  EXPECT_GT(trainer.best_evaluation_return(), -600.0);
  RecordProperty("best_mean_return", std::to_string(trainer.best_evaluation_return()));
}

}  // namespace
}  // namespace rcdpr::learning
