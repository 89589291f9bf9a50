#include "learning/td3/td3_agent.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "learning/common/random_generator.h"
#include "tests/test_utilities/allocation_counter.h"
#include "tests/test_utilities/reference_mlp.h"
#include "tests/test_utilities/td3_training.h"

namespace rcdpr::learning {
namespace {

using test::AllocationCounter;
using test::ReferenceForward;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Action bounds [-1, 3]: center 1, half-range 2, so every scaling by the half-range shows.
ActionBounds Bounds() { return ActionBounds(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 3.0f)); }

test::Td3Training TinyConfig(int batch_size = 4) {
  test::Td3Training config;
  config.actor_hidden_sizes = {3};
  config.critic_hidden_sizes = {5};
  config.batch_size = batch_size;
  config.seed = 17;
  return config;
}

Td3Agent MakeAgent(int observation_size, const ActionBounds& bounds, const test::Td3Training& config) {
  return Td3Agent(observation_size, bounds, config.td3(), config.seed, config.batch_size);
}

ReplayBatch RandomBatch(int batch_size, uint64_t seed) {
  RandomGenerator generator(seed);
  ReplayBatch batch(2, 1, batch_size);
  for (int j = 0; j < batch_size; ++j) {
    for (int i = 0; i < 2; ++i) {
      batch.observation(i, j) = static_cast<float>(generator.Uniform(-1.0, 1.0));
      batch.next_observation(i, j) = static_cast<float>(generator.Uniform(-1.0, 1.0));
    }
    batch.action(0, j) = static_cast<float>(generator.Uniform(-1.0, 3.0));
    batch.reward(0, j) = static_cast<float>(generator.Uniform(-2.0, 0.0));
    batch.not_done(0, j) = j == 1 ? 0.0f : 1.0f;
  }
  return batch;
}

Eigen::MatrixXd Stack(const Eigen::MatrixXf& top, const Eigen::MatrixXd& bottom) {
  Eigen::MatrixXd stacked(top.rows() + bottom.rows(), top.cols());
  stacked << top.cast<double>(), bottom;
  return stacked;
}

// y = r + 0.99 * not_done * min(Q1', Q2')(s', clip(pi'(s') + clip(0.2 * 2 * eps, -0.5 * 2, 0.5 * 2), -1, 3))
// evaluated by hand in double precision on the tiny target networks, with target critic 2 set to
// c - Q1' (c between the smallest and largest Q1' of the sample) so that the minimum picks critic 1
// for some samples and critic 2 for others, the target actor biased towards the upper bound, and
// noise draws that exceed the noise clip both ways.
TEST(Td3Agent, CriticTargetMatchesHandComputation) {
  Td3Agent agent = MakeAgent(2, Bounds(), TinyConfig());
  Mlp& target_actor = agent.mutable_target_actor();
  target_actor.mutable_parameters().tail(1)[0] = 1.5f;  // output bias: tanh near 0.9, a near 2.8
  const ReplayBatch batch = RandomBatch(4, 3);
  Eigen::MatrixXf eps(1, 4);
  eps << 5.0f, -10.0f, 0.3f, -0.7f;

  const Eigen::MatrixXd pi = ReferenceForward(agent.target_actor(), batch.next_observation.cast<double>());
  Eigen::MatrixXd next_action(1, 4);
  int noise_clipped = 0, action_clipped = 0, picks_critic1 = 0, picks_critic2 = 0;
  for (int j = 0; j < 4; ++j) {
    const double raw_noise = 0.2 * 2.0 * eps(0, j);
    const double noise = std::clamp(raw_noise, -1.0, 1.0);
    noise_clipped += noise != raw_noise;
    const double raw_action = 1.0 + 2.0 * pi(0, j) + noise;
    next_action(0, j) = std::clamp(raw_action, -1.0, 3.0);
    action_clipped += next_action(0, j) != raw_action;
  }
  const Eigen::MatrixXd critic_input = Stack(batch.next_observation, next_action);
  const Eigen::MatrixXd q1 = ReferenceForward(agent.target_critic1(), critic_input);
  // Non-terminal samples 0, 2, 3.
  const double c = std::max({q1(0, 0), q1(0, 2), q1(0, 3)}) + std::min({q1(0, 0), q1(0, 2), q1(0, 3)});
  Mlp& target_critic2 = agent.mutable_target_critic2();
  target_critic2.mutable_parameters() = agent.target_critic1().parameters();
  target_critic2.mutable_parameters().tail(6) *= -1.0f;  // output layer weights (5) and bias (1)
  target_critic2.mutable_parameters().tail(1)[0] += static_cast<float>(c);
  const Eigen::MatrixXd q2 = ReferenceForward(agent.target_critic2(), critic_input);
  Eigen::MatrixXf y(1, 4);
  agent.CalcCriticTarget(batch, eps, y);
  for (int j = 0; j < 4; ++j) {
    const double expected = batch.reward(0, j) + 0.99 * batch.not_done(0, j) * std::min(q1(0, j), q2(0, j));
    EXPECT_NEAR(y(0, j), expected, 1e-5) << "sample " << j;
    if (batch.not_done(0, j) != 0.0f) (q1(0, j) < q2(0, j) ? picks_critic1 : picks_critic2) += 1;
  }
  EXPECT_EQ(y(0, 1), batch.reward(0, 1));  // terminal: no bootstrap
  // The sample exercises every branch.
  EXPECT_EQ(noise_clipped, 2);
  EXPECT_GE(action_clipped, 1);
  EXPECT_GE(picks_critic1, 1);
  EXPECT_GE(picks_critic2, 1);
}

// Target policy smoothing clips the noise itself, not only the resulting action: with the target
// actor at the centre of the bounds (a zero output layer: tanh(0) = 0, a = 1), draws of +-3 give
// noise 0.2 * 2 * 3 = 1.2, clipped to 0.5 * 2 = 1, so actions 2 and 0, inside [-1, 3] either way
// (the action clip cannot do the noise clip's work). The target equals the hand computation at the
// clipped actions, and the one at the unclipped actions (2.2 and -0.2) differs from it.
TEST(Td3Agent, TargetPolicySmoothingClipsTheNoiseInsideTheActionBounds) {
  Td3Agent agent = MakeAgent(2, Bounds(), TinyConfig());
  agent.mutable_target_actor().mutable_parameters().tail(4).setZero();  // output layer: 3 weights, 1 bias
  const ReplayBatch batch = RandomBatch(4, 5);
  Eigen::MatrixXf eps(1, 4);
  eps << 3.0f, 0.0f, -3.0f, 0.5f;  // sample 1 is terminal
  Eigen::MatrixXf y(1, 4);
  agent.CalcCriticTarget(batch, eps, y);
  const auto target_at = [&](const Eigen::MatrixXd& actions) {
    const Eigen::MatrixXd input = Stack(batch.next_observation, actions);
    const Eigen::MatrixXd q1 = ReferenceForward(agent.target_critic1(), input);
    const Eigen::MatrixXd q2 = ReferenceForward(agent.target_critic2(), input);
    Eigen::VectorXd target(4);
    for (int j = 0; j < 4; ++j) {
      target[j] = batch.reward(0, j) + 0.99 * batch.not_done(0, j) * std::min(q1(0, j), q2(0, j));
    }
    return target;
  };
  Eigen::MatrixXd clipped(1, 4), unclipped(1, 4);
  clipped << 2.0, 1.0, 0.0, 1.2;
  unclipped << 2.2, 1.0, -0.2, 1.2;
  const Eigen::VectorXd expected = target_at(clipped);
  const Eigen::VectorXd without_clip = target_at(unclipped);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(y(0, j), expected[j], 1e-5) << "sample " << j;
  // Far beyond the tolerance above, so that an unclipped noise would fail it.
  EXPECT_GT(std::abs(expected[0] - without_clip[0]), 1e-4);
  EXPECT_GT(std::abs(expected[2] - without_clip[2]), 1e-4);
}

// The gradients the update applies are those of the TD3 losses: finite differences of
// mean((Q1(s, a) - y)^2) for the critic, and of -mean(Q1(s, center + h tanh-actor(s))) with the
// just-updated critic for the actor.
TEST(Td3Agent, UpdateUsesTheGradientsOfTheTd3Losses) {
  test::Td3Training config = TinyConfig();
  config.policy_delay = 1;
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  Td3Agent before = agent;
  const ReplayBatch batch = RandomBatch(4, 5);
  RandomGenerator generator = agent.generator();
  Eigen::MatrixXf eps(1, 4);
  generator.FillNormal(eps.data(), 4);
  Eigen::MatrixXf y(1, 4);
  before.CalcCriticTarget(batch, eps, y);

  const OffPolicyUpdateResult result = agent.Update(batch);
  ASSERT_TRUE(result.actor_updated);

  const Eigen::MatrixXd critic_input = Stack(batch.observation, batch.action.cast<double>());
  const auto critic_loss = [&](const Mlp& critic, const Eigen::VectorXd& p) {
    return (ReferenceForward(critic, p, critic_input) - y.cast<double>()).array().square().mean();
  };
  constexpr double kStep = 1e-6;
  const Eigen::VectorXd p1 = before.critic1().parameters().cast<double>();
  const Eigen::VectorXd p2 = before.critic2().parameters().cast<double>();
  EXPECT_NEAR(result.critic_loss, critic_loss(before.critic1(), p1) + critic_loss(before.critic2(), p2), 1e-5);
  for (int i = 0; i < p1.size(); ++i) {
    Eigen::VectorXd plus = p1, minus = p1;
    plus[i] += kStep;
    minus[i] -= kStep;
    const double expected = (critic_loss(before.critic1(), plus) - critic_loss(before.critic1(), minus)) / (2 * kStep);
    ASSERT_NEAR(agent.critic1().gradient()[i], expected, 1e-4 + 1e-4 * std::abs(expected)) << "critic parameter " << i;
  }

  const auto actor_loss = [&](const Eigen::VectorXd& p) {
    const Eigen::MatrixXd action =
        (1.0 + 2.0 * ReferenceForward(before.actor(), p, batch.observation.cast<double>()).array()).matrix();
    return -ReferenceForward(agent.critic1(), Stack(batch.observation, action)).mean();
  };
  const Eigen::VectorXd q = before.actor().parameters().cast<double>();
  EXPECT_NEAR(result.actor_loss, actor_loss(q), 1e-5);
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += kStep;
    minus[i] -= kStep;
    const double expected = (actor_loss(plus) - actor_loss(minus)) / (2 * kStep);
    ASSERT_NEAR(agent.actor().gradient()[i], expected, 1e-4 + 1e-4 * std::abs(expected)) << "actor parameter " << i;
  }
}

// With an anchor (fine-tuning) the actor's gradient is TD3+BC's: finite differences of
// -(alpha / mean|Q1|) mean Q1(s, pi(s)) + mean ||u(s) - u_0(s)||^2, mean|Q1| held at its value.
TEST(Td3Agent, AnAnchoredUpdateUsesTheGradientOfTheTd3PlusBcLoss) {
  test::Td3Training config = TinyConfig();
  config.policy_delay = 1;
  config.anchor_alpha = 2.5;
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  Mlp anchor = agent.actor();
  anchor.Initialize(42);
  agent.SetActor(anchor);
  ASSERT_EQ(agent.anchor_actor().parameters(), anchor.parameters());
  agent.mutable_actor().Initialize(41);  // away from its anchor, so that the behaviour term has a gradient
  const Td3Agent before = agent;
  const ReplayBatch batch = RandomBatch(4, 9);
  const OffPolicyUpdateResult result = agent.Update(batch);
  ASSERT_TRUE(result.actor_updated);

  const Eigen::MatrixXd observations = batch.observation.cast<double>();
  const Eigen::MatrixXd anchor_unit = ReferenceForward(anchor, observations);
  const auto q_of = [&](const Eigen::VectorXd& p) {
    const Eigen::MatrixXd action = (1.0 + 2.0 * ReferenceForward(before.actor(), p, observations).array()).matrix();
    return Eigen::MatrixXd(ReferenceForward(agent.critic1(), Stack(batch.observation, action)));
  };
  const Eigen::VectorXd q0 = before.actor().parameters().cast<double>();
  const double lambda = 2.5 / q_of(q0).cwiseAbs().mean();
  const auto actor_loss = [&](const Eigen::VectorXd& p) {
    const Eigen::MatrixXd unit = ReferenceForward(before.actor(), p, observations);
    return -lambda * q_of(p).mean() + (unit - anchor_unit).colwise().squaredNorm().mean();
  };
  EXPECT_NEAR(result.actor_loss, actor_loss(q0), 1e-4);
  constexpr double kStep = 1e-6;
  double largest = 0.0;
  for (int i = 0; i < q0.size(); ++i) {
    Eigen::VectorXd plus = q0, minus = q0;
    plus[i] += kStep;
    minus[i] -= kStep;
    const double expected = (actor_loss(plus) - actor_loss(minus)) / (2 * kStep);
    largest = std::max(largest, std::abs(expected));
    ASSERT_NEAR(agent.actor().gradient()[i], expected, 1e-4 + 1e-4 * std::abs(expected)) << "actor parameter " << i;
  }
  EXPECT_GT(largest, 1e-2);  // the check has something to check
}

TEST(Td3Agent, AnAnchorAtTheActorOnlyScalesTheGradientAndPlainTd3StoresNone) {
  // At u = u_0 the behaviour term's gradient vanishes: the anchored actor gradient is the plain one
  // times lambda. Only an anchored agent's state holds the anchor.
  test::Td3Training config = TinyConfig();
  config.policy_delay = 1;
  Td3Agent plain = MakeAgent(2, Bounds(), config);
  config.anchor_alpha = 1.0;
  Td3Agent anchored = MakeAgent(2, Bounds(), config);  // the same networks: the same seed
  const ReplayBatch batch = RandomBatch(4, 11);
  plain.Update(batch);
  anchored.Update(batch);
  const Eigen::VectorXf& g_plain = plain.actor().gradient();
  const Eigen::VectorXf& g_anchored = anchored.actor().gradient();
  const float lambda = g_anchored.dot(g_plain) / g_plain.squaredNorm();
  EXPECT_GT(lambda, 0.0f);
  EXPECT_LT((g_anchored - lambda * g_plain).norm(), 1e-5f * g_anchored.norm());
  BinaryWriter plain_bytes, anchored_bytes, actor_bytes;
  plain.WriteTo(&plain_bytes);
  anchored.WriteTo(&anchored_bytes);
  anchored.anchor_actor().WriteTo(&actor_bytes);
  EXPECT_EQ(anchored_bytes.bytes().size(), plain_bytes.bytes().size() + actor_bytes.bytes().size());
  Td3Agent restored = MakeAgent(2, Bounds(), config);
  BinaryReader reader(anchored_bytes.bytes(), "test");
  restored.ReadFrom(&reader);
  EXPECT_TRUE(reader.at_end());
  EXPECT_EQ(restored.anchor_actor().parameters(), anchored.anchor_actor().parameters());
}

TEST(Td3Agent, ActorAndTargetsUpdateEveryPolicyDelayCriticUpdates) {
  test::Td3Training config = TinyConfig();
  config.policy_delay = 3;
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  const ReplayBatch batch = RandomBatch(4, 9);
  for (int call = 1; call <= 7; ++call) {
    const Eigen::VectorXf actor = agent.actor().parameters();
    const Eigen::VectorXf critic = agent.critic1().parameters();
    const Eigen::VectorXf targets[3] = {agent.target_actor().parameters(), agent.target_critic1().parameters(),
                                        agent.target_critic2().parameters()};
    const OffPolicyUpdateResult result = agent.Update(batch);
    const bool expect_actor = call % 3 == 0;
    EXPECT_EQ(result.actor_updated, expect_actor) << "call " << call;
    EXPECT_EQ(agent.actor().parameters() != actor, expect_actor) << "call " << call;
    EXPECT_EQ(agent.target_actor().parameters() != targets[0], expect_actor) << "call " << call;
    EXPECT_EQ(agent.target_critic1().parameters() != targets[1], expect_actor) << "call " << call;
    EXPECT_EQ(agent.target_critic2().parameters() != targets[2], expect_actor) << "call " << call;
    EXPECT_NE(agent.critic1().parameters(), critic) << "call " << call;
  }
  EXPECT_EQ(agent.num_critic_updates(), 7);
  EXPECT_EQ(agent.num_actor_updates(), 2);
  EXPECT_EQ(agent.actor_optimizer().step_count(), 2);
  EXPECT_EQ(agent.critic1_optimizer().step_count(), 7);
}

// target <- tau * online + (1 - tau) * target, with the online networks after their update.
TEST(Td3Agent, PolyakUpdateOfAllThreeTargets) {
  test::Td3Training config = TinyConfig();
  config.policy_delay = 1;
  config.tau = 0.25;  // large, so that an error in the formula cannot hide in rounding
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  // Move the targets away from the online networks first.
  agent.mutable_target_actor().Initialize(1);
  agent.mutable_target_critic1().Initialize(2);
  agent.mutable_target_critic2().Initialize(3);
  const Eigen::VectorXf targets[3] = {agent.target_actor().parameters(), agent.target_critic1().parameters(),
                                      agent.target_critic2().parameters()};
  agent.Update(RandomBatch(4, 2));
  const Mlp* online[3] = {&agent.actor(), &agent.critic1(), &agent.critic2()};
  const Mlp* target[3] = {&agent.target_actor(), &agent.target_critic1(), &agent.target_critic2()};
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd expected = 0.25 * online[k]->parameters().cast<double>() + 0.75 * targets[k].cast<double>();
    EXPECT_LT((target[k]->parameters().cast<double>() - expected).cwiseAbs().maxCoeff(), 1e-6) << "network " << k;
  }
}

TEST(Td3Agent, SameSeedGivesBitIdenticalNetworks) {
  test::Td3Training config = TinyConfig(16);
  Td3Agent a = MakeAgent(2, Bounds(), config), b = MakeAgent(2, Bounds(), config);
  config.seed = 18;
  Td3Agent c = MakeAgent(2, Bounds(), config);
  for (int k = 0; k < 6; ++k) {
    const ReplayBatch batch = RandomBatch(16, 100 + k);
    a.Update(batch);
    b.Update(batch);
    c.Update(batch);
  }
  EXPECT_EQ(a.actor().parameters(), b.actor().parameters());
  EXPECT_EQ(a.critic1().parameters(), b.critic1().parameters());
  EXPECT_EQ(a.critic2().parameters(), b.critic2().parameters());
  EXPECT_EQ(a.target_actor().parameters(), b.target_actor().parameters());
  EXPECT_EQ(a.target_critic1().parameters(), b.target_critic1().parameters());
  EXPECT_EQ(a.target_critic2().parameters(), b.target_critic2().parameters());
  EXPECT_NE(a.actor().parameters(), c.actor().parameters());
}

TEST(Td3Agent, UpdateCriticsTakesUpdatesCriticStepsAndLeavesTheActor) {
  // Over one policy delay (2 calls) the critics' steps do not depend on the actor's: Update and
  // UpdateCritics must leave the same critics and critic targets, and only Update moves the actor.
  const test::Td3Training config = TinyConfig(8);
  Td3Agent full = MakeAgent(2, Bounds(), config), critics_only = MakeAgent(2, Bounds(), config);
  const Eigen::VectorXf actor = critics_only.actor().parameters();
  const Eigen::VectorXf target_critic = critics_only.target_critic1().parameters();
  for (int k = 0; k < 2; ++k) {
    const ReplayBatch batch = RandomBatch(8, 300 + k);
    EXPECT_TRUE(full.Update(batch).actor_updated == (k == 1));
    EXPECT_FALSE(critics_only.UpdateCritics(batch).actor_updated);
  }
  EXPECT_EQ(critics_only.critic1().parameters(), full.critic1().parameters());
  EXPECT_EQ(critics_only.critic2().parameters(), full.critic2().parameters());
  EXPECT_EQ(critics_only.target_critic1().parameters(), full.target_critic1().parameters());
  EXPECT_EQ(critics_only.target_critic2().parameters(), full.target_critic2().parameters());
  EXPECT_NE(critics_only.target_critic1().parameters(), target_critic);
  EXPECT_EQ(critics_only.actor().parameters(), actor);
  EXPECT_EQ(critics_only.target_actor().parameters(), actor);
  EXPECT_NE(full.actor().parameters(), actor);
  EXPECT_EQ(critics_only.num_critic_updates(), 2);
  EXPECT_EQ(critics_only.num_actor_updates(), 0);
}

TEST(Td3Agent, SetActorReplacesTheActorAndItsTargetOfTheSameShapeOnly) {
  const test::Td3Training config = TinyConfig();
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  Mlp given = agent.actor();
  given.Initialize(99);
  const Eigen::VectorXf critic = agent.critic1().parameters();
  agent.SetActor(given);
  EXPECT_EQ(agent.actor().parameters(), given.parameters());
  EXPECT_EQ(agent.target_actor().parameters(), given.parameters());
  EXPECT_EQ(agent.critic1().parameters(), critic);
  Eigen::VectorXf observation(2), action(1);
  observation << 0.3f, -0.7f;
  agent.CalcAction(observation, action);
  const double expected = 1.0 + 2.0 * ReferenceForward(given, Eigen::MatrixXd(observation.cast<double>()))(0, 0);
  EXPECT_NEAR(action[0], expected, 1e-5);

  const Mlp wider({2, 4, 1}, {Activation::kRelu, Activation::kTanh}, 1);
  EXPECT_THAT([&] { agent.SetActor(wider); }, ThrowsMessage<std::invalid_argument>(::testing::AllOf(
                                                  HasSubstr("Td3Agent::SetActor"), HasSubstr(wider.DescribeShape()),
                                                  HasSubstr(agent.actor().DescribeShape()))));
}

TEST(Td3Agent, RepeatedUpdatesOnOneBatchReduceTheCriticLoss) {
  test::Td3Training config = TinyConfig(8);
  config.critic_learning_rate = 1e-2;
  config.policy_delay = 1000;
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  const ReplayBatch batch = RandomBatch(8, 4);
  const float first = agent.Update(batch).critic_loss;
  float last = first;
  for (int k = 0; k < 200; ++k) last = agent.Update(batch).critic_loss;
  EXPECT_LT(last, 0.1f * first);
}

TEST(Td3Agent, ExplorationNoiseIsScaledToTheHalfRangeAndClipped) {
  test::Td3Training config = TinyConfig();
  Td3Agent agent = MakeAgent(2, Bounds(), config);
  agent.mutable_actor().mutable_parameters().tail(4).setZero();  // output layer: tanh(0) = 0, a = center
  const Eigen::VectorXf observation = Eigen::VectorXf::Constant(2, 0.3f);
  Eigen::VectorXf action(1);
  agent.CalcAction(observation, action);
  EXPECT_EQ(action[0], 1.0f);
  constexpr int kSamples = 20000;
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    agent.CalcExplorationAction(observation, action);
    sum += action[0] - 1.0;
    sum_squares += (action[0] - 1.0) * (action[0] - 1.0);
  }
  // std = exploration_noise * half-range = 0.1 * 2.
  EXPECT_NEAR(sum / kSamples, 0.0, 0.006);
  EXPECT_NEAR(std::sqrt(sum_squares / kSamples), 0.2, 0.006);

  config.exploration_noise = 5.0;
  Td3Agent noisy = MakeAgent(2, Bounds(), config);
  float low = 1.0f, high = 1.0f;
  for (int i = 0; i < 1000; ++i) {
    noisy.CalcExplorationAction(observation, action);
    low = std::min(low, action[0]);
    high = std::max(high, action[0]);
  }
  EXPECT_EQ(low, -1.0f);
  EXPECT_EQ(high, 3.0f);
}

TEST(Td3Agent, RandomActionsAreUniformOnTheBounds) {
  Td3Agent agent = MakeAgent(2, Bounds(), TinyConfig());
  Eigen::VectorXf action(1);
  double sum = 0.0, sum_squares = 0.0;
  constexpr int kSamples = 20000;
  for (int i = 0; i < kSamples; ++i) {
    agent.CalcRandomAction(action);
    ASSERT_GE(action[0], -1.0f);
    ASSERT_LE(action[0], 3.0f);
    sum += action[0];
    sum_squares += (action[0] - 1.0) * (action[0] - 1.0);
  }
  EXPECT_NEAR(sum / kSamples, 1.0, 0.03);
  EXPECT_NEAR(sum_squares / kSamples, 16.0 / 12.0, 0.04);
}

TEST(Td3Agent, RejectsMisuse) {
  test::Td3Training config = TinyConfig();
  config.noise_clip = -1.0;
  EXPECT_THAT(
      [&] { MakeAgent(2, Bounds(), config); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("noise_clip is invalid (expected a finite value >= 0, got -1)")));
  EXPECT_THAT([] { MakeAgent(0, Bounds(), TinyConfig()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("observation size must be positive (got 0)")));
  Td3Agent agent = MakeAgent(2, Bounds(), TinyConfig());
  EXPECT_THAT(
      [&] { agent.Update(RandomBatch(5, 1)); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("batch has 5 transitions of observation size 2 and action size 1 "
                                                     "(expected 4, 2, 1)")));
  Eigen::VectorXf action(2);
  EXPECT_THAT([&] { agent.CalcAction(Eigen::VectorXf::Zero(2), action); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("an action of size 1 (got 2 and 2)")));
}

// Once constructed, the agent's acting and learning paths allocate nothing.
TEST(Td3Agent, ActingAndUpdatingAllocateNothing) {
  test::Td3Training config;
  config.batch_size = 32;
  Td3Agent agent =
      MakeAgent(3, ActionBounds(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f)), config);
  ReplayBatch batch(3, 1, 32);
  batch.observation.setRandom();
  batch.next_observation.setRandom();
  batch.action.setRandom();
  batch.reward.setRandom();
  batch.not_done.setOnes();
  Eigen::VectorXf observation = Eigen::VectorXf::Constant(3, 0.5f);
  Eigen::VectorXf action(1);
  agent.Update(batch);
  agent.Update(batch);
  AllocationCounter counter;
  for (int i = 0; i < 10; ++i) {
    agent.CalcAction(observation, action);
    agent.CalcExplorationAction(observation, action);
    agent.CalcRandomAction(action);
    agent.Update(batch);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace rcdpr::learning
