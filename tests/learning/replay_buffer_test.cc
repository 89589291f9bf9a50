#include "learning/replay/replay_buffer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Transition i: observation (i, -i), action 10 i, reward 100 i, next observation (i + 0.5, 0),
// terminated when i is a multiple of 3.
void AddTransition(ReplayBuffer* buffer, int i) {
  Eigen::VectorXf observation(2), next(2), action(1);
  observation << static_cast<float>(i), static_cast<float>(-i);
  next << static_cast<float>(i) + 0.5f, 0.0f;
  action << 10.0f * static_cast<float>(i);
  buffer->Add(observation, action, 100.0f * static_cast<float>(i), next, i % 3 == 0);
}

TEST(ReplayBuffer, RingOverwritesOldestFirst) {
  ReplayBuffer buffer(2, 1, 3, 0);
  for (int i = 1; i <= 5; ++i) AddTransition(&buffer, i);
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.next_index(), 2);
  // Columns hold transitions 4, 5, 3: 4 and 5 overwrote 1 and 2.
  EXPECT_EQ(buffer.observations()(0, 0), 4.0f);
  EXPECT_EQ(buffer.observations()(0, 1), 5.0f);
  EXPECT_EQ(buffer.observations()(0, 2), 3.0f);
  EXPECT_EQ(buffer.actions()(0, 1), 50.0f);
  EXPECT_EQ(buffer.rewards()(0, 2), 300.0f);
  EXPECT_EQ(buffer.next_observations()(0, 0), 4.5f);
  EXPECT_EQ(buffer.not_dones()(0, 2), 0.0f);  // transition 3 terminated
  EXPECT_EQ(buffer.not_dones()(0, 0), 1.0f);
}

TEST(ReplayBuffer, SamplesOnlyStoredTransitionsAndKeepsThemWhole) {
  ReplayBuffer buffer(2, 1, 10, 3);
  for (int i = 1; i <= 4; ++i) AddTransition(&buffer, i);
  ReplayBatch batch(2, 1, 50);
  std::set<int> seen;
  for (int round = 0; round < 40; ++round) {
    buffer.Sample(&batch);
    for (int j = 0; j < batch.batch_size(); ++j) {
      const float i = batch.observation(0, j);
      ASSERT_TRUE(i == 1.0f || i == 2.0f || i == 3.0f || i == 4.0f) << i;
      ASSERT_EQ(batch.observation(1, j), -i);
      ASSERT_EQ(batch.action(0, j), 10.0f * i);
      ASSERT_EQ(batch.reward(0, j), 100.0f * i);
      ASSERT_EQ(batch.next_observation(0, j), i + 0.5f);
      ASSERT_EQ(batch.not_done(0, j), i == 3.0f ? 0.0f : 1.0f);
      seen.insert(static_cast<int>(i));
    }
  }
  EXPECT_EQ(seen.size(), 4u);
}

TEST(ReplayBuffer, SamplingIsUniform) {
  ReplayBuffer buffer(2, 1, 8, 5);
  for (int i = 0; i < 8; ++i) AddTransition(&buffer, i);
  ReplayBatch batch(2, 1, 100);
  std::vector<int> counts(8, 0);
  for (int round = 0; round < 200; ++round) {
    buffer.Sample(&batch);
    for (int j = 0; j < batch.batch_size(); ++j) ++counts[static_cast<int>(batch.observation(0, j))];
  }
  // 2500 expected per slot, standard deviation ~47.
  for (int count : counts) EXPECT_NEAR(count, 2500, 250);
}

TEST(ReplayBuffer, SameSeedSameSamples) {
  ReplayBuffer a(2, 1, 16, 11), b(2, 1, 16, 11), c(2, 1, 16, 12);
  for (int i = 0; i < 16; ++i) {
    AddTransition(&a, i);
    AddTransition(&b, i);
    AddTransition(&c, i);
  }
  ReplayBatch batch_a(2, 1, 32), batch_b(2, 1, 32), batch_c(2, 1, 32);
  a.Sample(&batch_a);
  b.Sample(&batch_b);
  c.Sample(&batch_c);
  EXPECT_EQ(batch_a.observation, batch_b.observation);
  EXPECT_NE(batch_a.observation, batch_c.observation);
}

TEST(ReplayBuffer, RejectsMisuse) {
  ReplayBuffer buffer(2, 1, 4, 0);
  ReplayBatch batch(2, 1, 3);
  EXPECT_THAT([&] { buffer.Sample(&batch); }, ThrowsMessage<std::logic_error>(HasSubstr("the buffer is empty")));
  EXPECT_THAT(
      [&] { buffer.Add(Eigen::VectorXf::Zero(3), Eigen::VectorXf::Zero(1), 0.0f, Eigen::VectorXf::Zero(2), false); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("expected observations of size 2 and an action of size 1 "
                                                     "(got 3, 2 and 1)")));
  AddTransition(&buffer, 1);
  ReplayBatch wrong(3, 1, 3);
  EXPECT_THAT([&] { buffer.Sample(&wrong); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("batch has observation size 3 and action size 1 (expected 2 and 1)")));
  EXPECT_THAT([] { ReplayBuffer(2, 1, 0, 0); }, ThrowsMessage<std::invalid_argument>(HasSubstr("capacity 0")));
}

}  // namespace
}  // namespace rcdpr::learning
