#include <gtest/gtest.h>

#include "learning/pendulum_env.h"
#include "learning/td3_config.h"
#include "learning/td3_trainer.h"

namespace rcdpr::learning {
namespace {

// End-to-end TD3 on Gym's Pendulum-v1, a shortened version of examples/pendulum_td3 (which runs
// the full 20,000-step known-answer check on 3 seeds, bar -250): 64-64 networks, batch 64,
// learning rate 1e-3, 1,000 warm-up steps, 7,000 steps in all, then 5 noise-free episodes whose
// mean return must exceed -600 (a random or untrained policy scores about -1,200 to -1,500; a
// swing-up policy -150 to -400 depending on the start states).
TEST(SlowTd3Pendulum, LearnsToSwingUpWithin7000Steps) {
  Td3Config config;
  config.actor_hidden_sizes = {64, 64};
  config.critic_hidden_sizes = {64, 64};
  config.batch_size = 64;
  config.actor_learning_rate = 1e-3;
  config.critic_learning_rate = 1e-3;
  config.warmup_steps = 1000;
  config.max_env_steps = 7000;
  config.episodes = 35;
  config.evaluation_period_steps = 0;
  config.evaluation_seeds = {1000, 1001, 1002, 1003, 1004};
  config.seed = 0;
  PendulumEnv environment;
  Td3Trainer trainer(&environment, config);
  trainer.Train();
  const EvaluationReport evaluation = trainer.Evaluate();
  EXPECT_GT(evaluation.mean_return, -600.0);
  RecordProperty("mean_return", std::to_string(evaluation.mean_return));
}

}  // namespace
}  // namespace rcdpr::learning
