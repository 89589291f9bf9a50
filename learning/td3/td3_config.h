#pragma once

#include <string>
#include <vector>

#include "learning/config/config_fields.h"
#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// The hyperparameters of a TD3 agent (Fujimoto, van Hoof and Meger 2018): its networks, TD3's own
// settings and the Adam optimisers'. Defaults are those of the authors' reference implementation
// (TD3.py), except the hidden layers: the reference uses 256-256, our default is 64-64. The
// training loop's settings (batch size, buffer, warm-up, run length, evaluations, seed) are an
// OffPolicyConfig.
struct Td3Config {
  // Throws FieldError naming the first invalid field and the expectation.
  void Validate() const;
  // The fields in a fixed order (see ConfigFields), and the inverse: throws std::invalid_argument
  // for a missing, unknown or malformed field.
  ConfigFields ToFields() const;
  static Td3Config FromFields(const ConfigFields& fields);
  // Whether `name` is one of this struct's fields.
  static bool HasField(const std::string& name);
  // Adds to `stored` (a checkpoint's settings) each field added after the first checkpoints
  // (anchor_alpha) that it lacks, at its default.
  static void AddFieldsAddedLater(ConfigFields* stored);

  // Networks. The critics see [observation; action]; the actor's output layer is tanh, scaled to the
  // action bounds; the critics' output layer is linear.
  std::vector<int> actor_hidden_sizes{64, 64};
  std::vector<int> critic_hidden_sizes{64, 64};
  Activation actor_hidden_activation = Activation::kRelu;
  Activation critic_hidden_activation = Activation::kRelu;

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
  // Fine-tuning from a given actor: 0 is TD3 as published. Above 0 the actor's loss is TD3+BC's
  // (Fujimoto and Gu 2021) with the actor it started from (the one SetActor gave, else its
  // initialisation) as the behaviour to stay near:
  //   -(anchor_alpha / mean|Q1(s, pi(s))|) mean Q1(s, pi(s)) + mean ||u(s) - u_0(s)||^2,
  // u the actor's tanh outputs (the action per half-range from the centre), u_0 the anchor's, the
  // mean|Q1| held constant in the gradient. TD3+BC's authors use 2.5; smaller stays nearer u_0.
  double anchor_alpha = 0.0;
};

}  // namespace rcdpr::learning
