#pragma once

#include "learning/environments/environment.h"
#include "learning/off_policy/off_policy_config.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "learning/td3/td3_agent.h"
#include "learning/td3/td3_config.h"

namespace rcdpr::test {

// TD3's hyperparameters and the training loop's settings in one struct, so that a test sets either
// by its name (config.policy_delay, config.batch_size) as one list.
struct Td3Training : learning::Td3Config, learning::OffPolicyConfig {
  const learning::Td3Config& td3() const { return *this; }
  const learning::OffPolicyConfig& loop() const { return *this; }
};

inline learning::OffPolicyTrainer MakeTd3Trainer(learning::Environment* environment, const Td3Training& config,
                                                 learning::Environment* evaluation_environment = nullptr) {
  return learning::OffPolicyTrainer(environment, learning::Td3Agent::Factory(config.td3()), config.loop(),
                                    evaluation_environment);
}

inline const learning::Td3Agent& Td3Of(const learning::OffPolicyTrainer& trainer) {
  return dynamic_cast<const learning::Td3Agent&>(trainer.algorithm());
}

// A TD3 agent with 8-unit networks on the pendulum, whose checkpoint after two episodes is a few
// kB: the checkpoint tests' run, and the run behind the checkpoint fuzzer's seed (make_fuzz_seeds)
// and the trainer that loads its inputs (checkpoint_fuzzer), which must agree or every load fails
// at its shape check.
inline Td3Training TinyTd3Training() {
  Td3Training config;
  config.actor_hidden_sizes = {8};
  config.critic_hidden_sizes = {8};
  config.batch_size = 16;
  config.buffer_capacity = 300;
  config.warmup_steps = 100;
  config.episodes = 2;
  config.evaluation_period_steps = 0;
  return config;
}

}  // namespace rcdpr::test
