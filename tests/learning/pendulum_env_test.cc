#include "learning/environments/pendulum_env.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/math/constants.h"

namespace rcdpr::learning {
namespace {

using systems::kPi;

Eigen::VectorXd Torque(double u) { return Eigen::VectorXd::Constant(1, u); }

TEST(PendulumEnv, HasGymSpaces) {
  PendulumEnv env;
  EXPECT_EQ(env.observation_size(), 3);
  EXPECT_EQ(env.action_size(), 1);
  EXPECT_EQ(env.action_low()[0], -2.0);
  EXPECT_EQ(env.action_high()[0], 2.0);
}

// One step from theta = 1, theta_dot = 0.5 with u = 1, worked by hand from Gym's pendulum.py:
//   cost = 1^2 + 0.1 * 0.25 + 0.001 * 1 = 1.026
//   theta_dot' = 0.5 + (15 sin(1) + 3) * 0.05 = 0.5 + (12.622064 + 3) * 0.05 = 1.281103
//   theta' = 1 + 1.281103 * 0.05 = 1.064055
TEST(PendulumEnv, StepMatchesHandComputation) {
  PendulumEnv env;
  env.Reset(0);
  env.SetState(1.0, 0.5);
  const StepResult& result = env.Step(Torque(1.0));
  EXPECT_NEAR(result.reward, -1.026, 1e-12);
  const double theta_dot = 0.5 + (15.0 * std::sin(1.0) + 3.0) * 0.05;
  EXPECT_NEAR(theta_dot, 1.281103, 1e-6);
  EXPECT_NEAR(1.0 + theta_dot * 0.05, 1.064055, 1e-6);
  EXPECT_NEAR(env.theta_dot_rad_per_s(), theta_dot, 1e-12);
  EXPECT_NEAR(env.theta_rad(), 1.0 + theta_dot * 0.05, 1e-12);
  EXPECT_NEAR(result.observation[0], std::cos(1.0 + theta_dot * 0.05), 1e-12);
  EXPECT_NEAR(result.observation[1], std::sin(1.0 + theta_dot * 0.05), 1e-12);
  EXPECT_NEAR(result.observation[2], theta_dot, 1e-12);
  EXPECT_FALSE(result.terminated);
  EXPECT_FALSE(result.truncated);
}

TEST(PendulumEnv, CostNormalizesTheAngleAndClipsTorqueAndSpeed) {
  PendulumEnv env;
  env.Reset(0);
  // theta = 7 rad is 7 - 2 pi = 0.7168 rad from upright; u = 5 is clipped to 2.
  env.SetState(7.0, 0.0);
  const double angle = 7.0 - 2.0 * kPi;
  EXPECT_NEAR(env.Step(Torque(5.0)).reward, -(angle * angle + 0.001 * 4.0), 1e-12);
  EXPECT_NEAR(env.theta_dot_rad_per_s(), (15.0 * std::sin(7.0) + 6.0) * 0.05, 1e-12);
  // -7 rad: Python's modulo keeps the normalized angle in [-pi, pi).
  env.SetState(-7.0, 0.0);
  EXPECT_NEAR(env.Step(Torque(0.0)).reward, -angle * angle, 1e-12);
  env.SetState(0.5, 7.9);
  env.Step(Torque(2.0));
  EXPECT_EQ(env.theta_dot_rad_per_s(), 8.0);
}

TEST(PendulumEnv, UprightAtRestIsAnEquilibriumWithZeroCost) {
  PendulumEnv env;
  env.Reset(0);
  env.SetState(0.0, 0.0);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(env.Step(Torque(0.0)).reward, 0.0);
  EXPECT_EQ(env.theta_rad(), 0.0);
}

TEST(PendulumEnv, TruncatesAfter200StepsAndNeverTerminates) {
  PendulumEnv env;
  env.Reset(3);
  for (int i = 1; i <= 200; ++i) {
    const StepResult& result = env.Step(Torque(0.3));
    ASSERT_FALSE(result.terminated);
    ASSERT_EQ(result.truncated, i == 200) << i;
    ASSERT_EQ(env.episode_step(), i);
  }
  env.Reset(4);
  EXPECT_EQ(env.episode_step(), 0);
}

TEST(PendulumEnv, ResetIsSeededAndUniformOnTheGymRanges) {
  PendulumEnv env;
  const Eigen::VectorXd first = env.Reset(42);
  const double theta = env.theta_rad();
  EXPECT_EQ(env.Reset(42), first);
  EXPECT_EQ(env.theta_rad(), theta);
  EXPECT_NE(env.Reset(43), first);
  double max_theta = 0.0, max_speed = 0.0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const Eigen::VectorXd& observation = env.Reset(seed);
    ASSERT_LE(std::abs(env.theta_rad()), kPi);
    ASSERT_LE(std::abs(env.theta_dot_rad_per_s()), 1.0);
    ASSERT_NEAR(observation[0], std::cos(env.theta_rad()), 1e-15);
    ASSERT_NEAR(observation[1], std::sin(env.theta_rad()), 1e-15);
    ASSERT_EQ(observation[2], env.theta_dot_rad_per_s());
    max_theta = std::max(max_theta, std::abs(env.theta_rad()));
    max_speed = std::max(max_speed, std::abs(env.theta_dot_rad_per_s()));
  }
  EXPECT_GT(max_theta, 3.1);
  EXPECT_GT(max_speed, 0.99);
}

}  // namespace
}  // namespace rcdpr::learning
