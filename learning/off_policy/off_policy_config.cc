#include "learning/off_policy/off_policy_config.h"

#include <string>

namespace rcdpr::learning {
namespace {

const FieldTable<OffPolicyConfig>& OffPolicyTable() {
  static const FieldTable<OffPolicyConfig> table =
      FieldTable<OffPolicyConfig>("OffPolicyConfig::FromFields")
          .Add("batch_size", &OffPolicyConfig::batch_size)
          .Add("buffer_capacity", &OffPolicyConfig::buffer_capacity)
          .Add("warmup_steps", &OffPolicyConfig::warmup_steps)
          .Add("episodes", &OffPolicyConfig::episodes)
          .Add("max_env_steps", &OffPolicyConfig::max_env_steps)
          .Add("updates_per_step", &OffPolicyConfig::updates_per_step)
          .Add("actor_start_steps", &OffPolicyConfig::actor_start_steps)
          .Add("evaluation_period_steps", &OffPolicyConfig::evaluation_period_steps)
          .Add("evaluation_seeds", &OffPolicyConfig::evaluation_seeds)
          .Add("seed", &OffPolicyConfig::seed);
  return table;
}

std::string Range(int64_t low, int64_t high) {
  return "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
}

}  // namespace

void OffPolicyConfig::Validate() const {
  // Each range far beyond what Table I or the TD3 reference uses (batches up to 2048, buffers up to
  // 10^6, 5000 episodes), and small enough that a typo cannot ask for an allocation beyond the
  // machine (a 10^7-transition buffer of the rCDPR's observations is about 2 GB) or a run of years.
  constexpr int kMaxBatchSize = 65536;
  constexpr int kMaxBufferCapacity = 10000000;
  constexpr int64_t kMaxSteps = 10000000000;  // 10^10 environment steps
  constexpr int kMaxEpisodes = 1000000;
  constexpr int kMaxUpdatesPerStep = 100;
  constexpr size_t kMaxEvaluationSeeds = 1000;
  const std::string caller = "OffPolicyConfig::Validate";
  using internal::FormatField;
  RequireField(batch_size >= 1 && batch_size <= kMaxBatchSize, caller, "batch_size", Range(1, kMaxBatchSize),
               FormatField(batch_size));
  RequireField(buffer_capacity >= 1 && buffer_capacity <= kMaxBufferCapacity, caller, "buffer_capacity",
               Range(1, kMaxBufferCapacity), FormatField(buffer_capacity));
  RequireField(warmup_steps >= 0 && warmup_steps <= kMaxSteps, caller, "warmup_steps", Range(0, kMaxSteps),
               FormatField(warmup_steps));
  RequireField(episodes >= 0 && episodes <= kMaxEpisodes, caller, "episodes", Range(0, kMaxEpisodes),
               FormatField(episodes));
  RequireField(max_env_steps >= 0 && max_env_steps <= kMaxSteps, caller, "max_env_steps",
               Range(0, kMaxSteps) + " (0: no limit)", FormatField(max_env_steps));
  RequireField(updates_per_step >= 0 && updates_per_step <= kMaxUpdatesPerStep, caller, "updates_per_step",
               Range(0, kMaxUpdatesPerStep), FormatField(updates_per_step));
  RequireField(actor_start_steps >= 0 && actor_start_steps <= kMaxSteps, caller, "actor_start_steps",
               Range(0, kMaxSteps) + " (0: the actor trains from the first update)", FormatField(actor_start_steps));
  RequireField(evaluation_period_steps >= 0 && evaluation_period_steps <= kMaxSteps, caller, "evaluation_period_steps",
               Range(0, kMaxSteps) + " (0: never)", FormatField(evaluation_period_steps));
  RequireField(evaluation_seeds.size() <= kMaxEvaluationSeeds, caller, "evaluation_seeds",
               "at most " + std::to_string(kMaxEvaluationSeeds) + " seeds",
               std::to_string(evaluation_seeds.size()) + " seeds");
  RequireField(evaluation_period_steps == 0 || !evaluation_seeds.empty(), caller, "evaluation_seeds",
               "at least one seed when evaluation_period_steps > 0", "none");
}

ConfigFields OffPolicyConfig::ToFields() const { return OffPolicyTable().ToFields(*this); }

OffPolicyConfig OffPolicyConfig::FromFields(const ConfigFields& fields) { return OffPolicyTable().FromFields(fields); }

bool OffPolicyConfig::HasField(const std::string& name) { return OffPolicyTable().Has(name); }

void OffPolicyConfig::AddFieldsAddedLater(ConfigFields* stored) {
  learning::AddFieldsAddedLater(OffPolicyConfig{}.ToFields(), {"actor_start_steps"}, stored);
}

}  // namespace rcdpr::learning
