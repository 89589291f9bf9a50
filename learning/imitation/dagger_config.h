#pragma once

#include <cstdint>
#include <vector>

#include "learning/config/config_fields.h"
#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// The settings of DAgger (DaggerTrainer; Ross, Gordon and Bagnell 2011): a student actor learns a
// teacher's actions on the states it visits itself. Round i collects episodes_per_round episodes
// in which each step is the teacher's with probability beta_i = first_teacher_share *
// teacher_share_decay^i (else the student's), labels every visited state with the teacher's
// action, adds them to the aggregated dataset (at most max_samples, the oldest dropped first),
// then trains the student for epochs_per_round passes over it in shuffled minibatches with Adam
// (its learning rate decaying by learning_rate_decay per round).
// After every round the student is evaluated on the held-out evaluation_seeds and the best kept.
struct DaggerConfig {
  // Throws FieldError naming the first invalid field and the expectation.
  void Validate() const;
  // The fields in a fixed order (see ConfigFields), and the inverse.
  ConfigFields ToFields() const;
  static DaggerConfig FromFields(const ConfigFields& fields);
  static bool HasField(const std::string& name);

  int rounds = 10;
  int episodes_per_round = 200;
  // Round 0 with share 1 is behaviour cloning on the teacher's own rollouts.
  double first_teacher_share = 1.0;
  double teacher_share_decay = 0.5;
  int epochs_per_round = 200;
  int batch_size = 256;
  int max_samples = 1000000;
  // The student's hidden layers (its output is a tanh layer onto the action bounds, as a TD3 actor).
  std::vector<int> hidden_sizes{128, 128};
  Activation hidden_activation = Activation::kRelu;
  double learning_rate = 1e-3;
  // Round i trains at learning_rate * learning_rate_decay^i.
  double learning_rate_decay = 1.0;
  double adam_beta1 = 0.9;
  double adam_beta2 = 0.999;
  double adam_epsilon = 1e-8;
  std::vector<uint64_t> evaluation_seeds{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  // Seeds the student's initial weights, the mixing, the shuffles and the episodes' resets.
  uint64_t seed = 0;
};

}  // namespace rcdpr::learning
