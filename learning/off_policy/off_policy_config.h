#pragma once

#include <cstdint>
#include <vector>

#include "learning/config/config_fields.h"

namespace rcdpr::learning {

// The settings of the off-policy training loop (OffPolicyTrainer), whatever the algorithm: the
// replay buffer and its minibatches, the warm-up, the run length, the updates per step, the
// held-out evaluations and the run's seed. Defaults are those of the TD3 authors' main.py.
struct OffPolicyConfig {
  // Throws FieldError naming the first invalid field and the expectation.
  void Validate() const;
  // The fields in a fixed order (see ConfigFields), and the inverse: throws std::invalid_argument
  // for a missing, unknown or malformed field.
  ConfigFields ToFields() const;
  static OffPolicyConfig FromFields(const ConfigFields& fields);
  // Whether `name` is one of this struct's fields.
  static bool HasField(const std::string& name);
  // Adds to the settings `stored` (a checkpoint's) each field it lacks that was added after the
  // first checkpoints were written (actor_start_steps), at its default: the value those runs had.
  static void AddFieldsAddedLater(ConfigFields* stored);

  int batch_size = 256;
  int buffer_capacity = 1000000;
  // Environment steps with uniformly random actions and no updates at the start of training.
  int64_t warmup_steps = 25000;
  // Training ends after this many episodes or max_env_steps environment steps, whichever is first.
  int episodes = 1000;
  // 0: no step limit.
  int64_t max_env_steps = 0;
  // Gradient updates per environment step after the warm-up.
  int updates_per_step = 1;
  // The updates after environment steps 1..actor_start_steps train the critics only, leaving the
  // actor as it is (OffPolicyAlgorithm::UpdateCritics): a run that starts from a given actor
  // (OffPolicyTrainer::StartFrom) lets its critics learn that actor's values before the actor
  // follows them. 0: every update trains the actor too (TD3 as published).
  int64_t actor_start_steps = 0;
  // Evaluate the noise-free actor at the first episode end at or after every multiple of this many
  // environment steps (0: never), one episode per evaluation seed.
  int64_t evaluation_period_steps = 5000;
  std::vector<uint64_t> evaluation_seeds{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  // Seeds the algorithm (its networks and noise), the replay sampling and the training episodes'
  // resets.
  uint64_t seed = 0;
};

}  // namespace rcdpr::learning
