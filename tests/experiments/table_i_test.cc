#include "experiments/config/table_i.h"

#include <gtest/gtest.h>

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;

// The paper's Table I, row by row, on the TD3 and loop defaults.
TEST(TableI, ThePapersRowsOnTheReferenceDefaults) {
  struct Expected {
    Agent agent;
    int episodes;
    double critic_lr;
    double actor_lr;
    int buffer;
    int batch;
  };
  for (const Expected& row :
       {Expected{Agent::kTau, 500, 1e-3, 1e-3, 10000, 512}, Expected{Agent::kEndToEnd, 5000, 1e-3, 1e-3, 100000, 2048},
        Expected{Agent::kSlider, 500, 1e-3, 1e-5, 50000, 1024},
        Expected{Agent::kTension, 1000, 1e-3, 1e-5, 50000, 2048}}) {
    SCOPED_TRACE(cdpr::AgentName(row.agent));
    learning::Td3Config td3;
    learning::OffPolicyConfig loop;
    ApplyTableI(row.agent, &td3, &loop);
    EXPECT_EQ(loop.episodes, row.episodes);
    EXPECT_EQ(td3.critic_learning_rate, row.critic_lr);
    EXPECT_EQ(td3.actor_learning_rate, row.actor_lr);
    EXPECT_EQ(loop.buffer_capacity, row.buffer);
    EXPECT_EQ(loop.batch_size, row.batch);
    EXPECT_EQ(td3.tau, 0.005);
    EXPECT_EQ(loop.warmup_steps, 25000);
    EXPECT_NO_THROW(td3.Validate());
    EXPECT_NO_THROW(loop.Validate());
  }
}

}  // namespace
}  // namespace rcdpr::experiments
