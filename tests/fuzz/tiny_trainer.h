#pragma once

#include "learning/td3/td3_config.h"

namespace rcdpr::fuzz {

// The training run behind the checkpoint fuzzer's seed (make_fuzz_seeds) and the trainer that
// loads its inputs (checkpoint_fuzzer): a TD3 agent with 8-unit networks on the pendulum, whose
// checkpoint after two episodes is a few kB. Both must agree, or every load fails at its shape check.
inline learning::Td3Config TinyTrainerConfig() {
  learning::Td3Config config;
  config.actor_hidden_sizes = {8};
  config.critic_hidden_sizes = {8};
  config.batch_size = 16;
  config.buffer_capacity = 300;
  config.warmup_steps = 100;
  config.episodes = 2;
  config.evaluation_period_steps = 0;
  return config;
}

}  // namespace rcdpr::fuzz
