#include "learning/environments/environment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Counts steps; terminates at step 3; observation [seed, step].
class CountingEnv final : public Environment {
 public:
  CountingEnv() : Environment(2, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)) {}
  bool resize_observation = false;

 private:
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override {
    seed_ = static_cast<double>(seed);
    step_ = 0;
    observation << seed_, 0.0;
  }
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) override {
    ++step_;
    if (resize_observation)
      result->observation.resize(5);
    else
      result->observation << seed_, static_cast<double>(step_);
    result->reward = action[0];
    result->terminated = step_ == 3;
  }
  double seed_ = 0.0;
  int step_ = 0;
};

TEST(Environment, ResetAndStepFollowTheEpisodeProtocol) {
  CountingEnv env;
  EXPECT_EQ(env.observation_size(), 2);
  EXPECT_EQ(env.action_size(), 1);
  const Eigen::VectorXd action = Eigen::VectorXd::Constant(1, 0.5);
  EXPECT_THAT([&] { env.Step(action); }, ThrowsMessage<std::logic_error>(HasSubstr("no episode is running")));
  EXPECT_EQ(env.Reset(7)[0], 7.0);
  EXPECT_FALSE(env.Step(action).terminated);
  EXPECT_EQ(env.Step(action).observation[1], 2.0);
  const StepResult& last = env.Step(action);
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.reward, 0.5);
  EXPECT_THAT([&] { env.Step(action); }, ThrowsMessage<std::logic_error>(HasSubstr("call Reset first")));
  env.Reset(1);
  EXPECT_THAT([&] { env.Step(Eigen::VectorXd::Zero(2)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Environment::Step: action has size 2 (expected 1)")));
  env.resize_observation = true;
  EXPECT_THAT([&] { env.Step(action); }, ThrowsMessage<std::logic_error>(HasSubstr("resized the observation to 5")));
}

TEST(Environment, ANonFiniteActionIsRefusedBeforeTheEnvironmentSeesIt) {
  CountingEnv env;
  env.Reset(4);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THAT([&] { env.Step(Eigen::VectorXd::Constant(1, bad)); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("Environment::Step: action entry 0 is ")));
  }
  EXPECT_EQ(env.Step(Eigen::VectorXd::Constant(1, 0.5)).observation[1], 1.0);  // the first step taken
}

class BadBoundsEnv final : public Environment {
 public:
  explicit BadBoundsEnv(double high) : Environment(1, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, high)) {}

 private:
  void DoReset(uint64_t, Eigen::Ref<Eigen::VectorXd>) override {}
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>&, StepResult*) override {}
};

TEST(Environment, RejectsInvalidBounds) {
  EXPECT_THAT([] { BadBoundsEnv env(0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("action dimension 0 needs finite low < high")));
}

}  // namespace
}  // namespace rcdpr::learning
