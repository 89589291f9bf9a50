#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// A Td3Config field is invalid (Validate) or malformed (FromFields); field() names it.
class Td3FieldError : public std::invalid_argument {
 public:
  Td3FieldError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Every hyperparameter of a TD3 agent (Fujimoto, van Hoof and Meger 2018) and of its training loop.
// Defaults are those of the authors' reference implementation (TD3.py and main.py), except the
// hidden layers: the reference uses 256-256, our default for the rCDPR is 64-64.
// FromTableI gives the four agents of the paper's Table I.
struct Td3Config {
  // The paper's Table I for one agent: "tau" (A_tau), "end-to-end" (A_ls,tau), "slider" (dA_ls) or
  // "tension" (dA_tau). Sets episodes, critic_learning_rate, actor_learning_rate, buffer_capacity and
  // batch_size; every other field keeps its default. Throws std::invalid_argument for another name.
  static Td3Config FromTableI(const std::string& agent);

  // Throws Td3FieldError naming the first invalid field and the expectation.
  void Validate() const;

  // The configuration as (name, value) text pairs in a fixed order, exact for every value (doubles
  // with 17 significant digits): for checkpoints, logs and comparisons.
  std::vector<std::pair<std::string, std::string>> ToFields() const;
  // Inverse of ToFields; throws std::invalid_argument for a missing, unknown or malformed field.
  static Td3Config FromFields(const std::vector<std::pair<std::string, std::string>>& fields);

  // Networks. The critics see [observation; action]; the actor's output layer is tanh, scaled to the
  // action bounds; the critics' output layer is linear.
  std::vector<int> actor_hidden_sizes{64, 64};
  std::vector<int> critic_hidden_sizes{64, 64};
  Activation actor_hidden_activation = Activation::kRelu;
  Activation critic_hidden_activation = Activation::kRelu;

  // TD3.
  double discount = 0.99;
  // Polyak factor of the target updates: target <- tau * online + (1 - tau) * target.
  double tau = 0.005;
  // Target policy smoothing noise std and clip, as fractions of the action half-range.
  double policy_noise = 0.2;
  double noise_clip = 0.5;
  // Critic updates per actor (and target) update.
  int policy_delay = 2;
  // Exploration noise std as a fraction of the action half-range.
  double exploration_noise = 0.1;
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 3e-4;
  double adam_beta1 = 0.9;
  double adam_beta2 = 0.999;
  double adam_epsilon = 1e-8;
  int batch_size = 256;
  int buffer_capacity = 1000000;

  // Training loop.
  // Environment steps with uniformly random actions and no updates at the start of training.
  int64_t warmup_steps = 25000;
  // Training ends after this many episodes or max_env_steps environment steps, whichever is first.
  int episodes = 1000;
  // 0: no step limit.
  int64_t max_env_steps = 0;
  // Gradient updates per environment step after the warm-up.
  int updates_per_step = 1;
  // Evaluate the noise-free actor at the first episode end at or after every multiple of this many
  // environment steps (0: never), one episode per evaluation seed.
  int64_t evaluation_period_steps = 5000;
  std::vector<uint64_t> evaluation_seeds{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  // Seeds the networks, the noise, the replay sampling and the training episodes' resets.
  uint64_t seed = 0;
};

}  // namespace rcdpr::learning
