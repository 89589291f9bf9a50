#pragma once

#include "cdpr/learning/cdpr_environment.h"
#include "learning/off_policy/off_policy_config.h"
#include "learning/td3/td3_config.h"

namespace rcdpr::experiments {

// One agent's row of the paper's Table I: its training budget, learning rates, replay buffer and
// minibatch size. Every other TD3 setting keeps the reference implementation's default.
struct TableIRow {
  int episodes;
  double critic_learning_rate;
  double actor_learning_rate;
  int buffer_capacity;
  int batch_size;
};

// The row of A_tau (kTau), A_ls,tau (kEndToEnd), dA_ls (kSlider) or dA_tau (kTension).
const TableIRow& TableI(cdpr::Agent agent);

// Table I's row of `agent` written into TD3's hyperparameters and the training loop's settings.
void ApplyTableI(cdpr::Agent agent, learning::Td3Config* td3, learning::OffPolicyConfig* loop);

}  // namespace rcdpr::experiments
