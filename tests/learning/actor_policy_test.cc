#include "learning/networks/actor_policy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "tests/test_utilities/allocation_counter.h"
#include "tests/test_utilities/reference_mlp.h"

namespace rcdpr::learning {
namespace {

using test::AllocationCounter;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ActorPolicy MakePolicy() {
  Mlp actor({3, 64, 64, 2}, {Activation::kRelu, Activation::kRelu, Activation::kTanh}, 3);
  Eigen::VectorXf low(2), high(2);
  low << -2.0f, 0.5f;
  high << 2.0f, 2.0f;
  return ActorPolicy(actor, ActionBounds(low, high));
}

TEST(ActorPolicy, ActionIsTheScaledTanhOutput) {
  ActorPolicy policy = MakePolicy();
  Eigen::VectorXf observation(3);
  observation << 0.2f, -0.4f, 1.3f;
  Eigen::VectorXf action(2);
  policy.CalcAction(observation, action);
  const Eigen::MatrixXd unit = test::ReferenceForward(policy.actor(), observation.cast<double>());
  EXPECT_NEAR(action[0], 0.0 + 2.0 * unit(0, 0), 1e-5);
  EXPECT_NEAR(action[1], 1.25 + 0.75 * unit(1, 0), 1e-5);
  Eigen::VectorXd action_double(2);
  policy.CalcAction(Eigen::VectorXd(observation.cast<double>()), action_double);
  EXPECT_EQ(action_double, action.cast<double>());
  Mlp::Workspace workspace(policy.actor(), 1);
  Eigen::VectorXf action_shared(2);
  static_cast<const ActorPolicy&>(policy).CalcAction(observation, action_shared, &workspace);
  EXPECT_EQ(action_shared, action);
}

TEST(ActorPolicy, RejectsMismatchedActorsAndSizes) {
  Mlp linear({3, 2}, {Activation::kIdentity}, 0);
  EXPECT_THAT([&] { ActorPolicy(linear, ActionBounds(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2))); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("actor must end in a tanh layer of 2 outputs")));
  ActorPolicy policy = MakePolicy();
  Eigen::VectorXf action(2);
  EXPECT_THAT(
      [&] { policy.CalcAction(Eigen::VectorXf::Zero(4), action); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("expected an observation of size 3 and an action of size 2 "
                                                     "(got 4 and 2)")));
}

// The counter itself sees both kinds of allocation it must catch.
TEST(AllocationCounter, SeesOperatorNewAndEigenMalloc) {
  AllocationCounter counter;
  auto pointer = std::make_unique<int>(3);
  EXPECT_GE(counter.count(), 1);
  const int64_t after_new = counter.count();
  Eigen::VectorXf v = Eigen::VectorXf::Zero(100);
  EXPECT_GT(counter.count(), after_new);
  EXPECT_EQ(v.size() + *pointer, 103);
}

TEST(ActorPolicy, SingleSampleInferenceAllocatesNothing) {
  ActorPolicy policy = MakePolicy();
  Eigen::VectorXf observation(3);
  observation << 0.2f, -0.4f, 1.3f;
  Eigen::VectorXf action(2);
  Eigen::VectorXd observation_double = observation.cast<double>();
  Eigen::VectorXd action_double(2);
  Mlp::Workspace workspace(policy.actor(), 1);
  policy.CalcAction(observation, action);
  policy.CalcAction(observation_double, action_double);
  AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    observation[0] = 0.01f * static_cast<float>(i);
    policy.CalcAction(observation, action);
    policy.CalcAction(observation_double, action_double);
    static_cast<const ActorPolicy&>(policy).CalcAction(observation, action, &workspace);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace rcdpr::learning
