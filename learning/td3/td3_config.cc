#include "learning/td3/td3_config.h"

#include <cmath>
#include <string>

namespace rcdpr::learning {
namespace {

const FieldTable<Td3Config>& Td3Table() {
  static const FieldTable<Td3Config> table = FieldTable<Td3Config>("Td3Config::FromFields")
                                                 .Add("actor_hidden_sizes", &Td3Config::actor_hidden_sizes)
                                                 .Add("critic_hidden_sizes", &Td3Config::critic_hidden_sizes)
                                                 .Add("actor_hidden_activation", &Td3Config::actor_hidden_activation)
                                                 .Add("critic_hidden_activation", &Td3Config::critic_hidden_activation)
                                                 .Add("discount", &Td3Config::discount)
                                                 .Add("tau", &Td3Config::tau)
                                                 .Add("policy_noise", &Td3Config::policy_noise)
                                                 .Add("noise_clip", &Td3Config::noise_clip)
                                                 .Add("policy_delay", &Td3Config::policy_delay)
                                                 .Add("exploration_noise", &Td3Config::exploration_noise)
                                                 .Add("actor_learning_rate", &Td3Config::actor_learning_rate)
                                                 .Add("critic_learning_rate", &Td3Config::critic_learning_rate)
                                                 .Add("adam_beta1", &Td3Config::adam_beta1)
                                                 .Add("adam_beta2", &Td3Config::adam_beta2)
                                                 .Add("adam_epsilon", &Td3Config::adam_epsilon)
                                                 .Add("anchor_alpha", &Td3Config::anchor_alpha);
  return table;
}

}  // namespace

void Td3Config::Validate() const {
  // Far beyond the TD3 reference (256-256) and our 64-64 networks.
  constexpr int kMaxHiddenLayers = 8;
  constexpr int kMaxLayerSize = 4096;
  constexpr int kMaxPolicyDelay = 1000;
  const auto sizes_in_range = [](const std::vector<int>& sizes) {
    if (sizes.size() > static_cast<size_t>(kMaxHiddenLayers)) return false;
    for (int size : sizes) {
      if (size < 1 || size > kMaxLayerSize) return false;
    }
    return true;
  };
  const std::string caller = "Td3Config::Validate";
  const std::string sizes_expectation =
      "at most " + std::to_string(kMaxHiddenLayers) + " sizes in [1, " + std::to_string(kMaxLayerSize) + "]";
  const auto finite_at_least = [](double value, double low) { return value >= low && std::isfinite(value); };
  const auto finite_positive = [](double value) { return value > 0.0 && std::isfinite(value); };
  using internal::FormatField;
  RequireField(sizes_in_range(actor_hidden_sizes), caller, "actor_hidden_sizes", sizes_expectation,
               FormatField(actor_hidden_sizes));
  RequireField(sizes_in_range(critic_hidden_sizes), caller, "critic_hidden_sizes", sizes_expectation,
               FormatField(critic_hidden_sizes));
  RequireField(discount >= 0.0 && discount <= 1.0, caller, "discount", "a value in [0, 1]", FormatField(discount));
  RequireField(tau > 0.0 && tau <= 1.0, caller, "tau", "a value in (0, 1]", FormatField(tau));
  RequireField(finite_at_least(policy_noise, 0.0), caller, "policy_noise", "a finite value >= 0",
               FormatField(policy_noise));
  RequireField(finite_at_least(noise_clip, 0.0), caller, "noise_clip", "a finite value >= 0", FormatField(noise_clip));
  RequireField(policy_delay >= 1 && policy_delay <= kMaxPolicyDelay, caller, "policy_delay",
               "an integer in [1, " + std::to_string(kMaxPolicyDelay) + "]", FormatField(policy_delay));
  RequireField(finite_at_least(exploration_noise, 0.0), caller, "exploration_noise", "a finite value >= 0",
               FormatField(exploration_noise));
  RequireField(finite_positive(actor_learning_rate), caller, "actor_learning_rate", "a finite value > 0",
               FormatField(actor_learning_rate));
  RequireField(finite_positive(critic_learning_rate), caller, "critic_learning_rate", "a finite value > 0",
               FormatField(critic_learning_rate));
  RequireField(adam_beta1 >= 0.0 && adam_beta1 < 1.0, caller, "adam_beta1", "a value in [0, 1)",
               FormatField(adam_beta1));
  RequireField(adam_beta2 >= 0.0 && adam_beta2 < 1.0, caller, "adam_beta2", "a value in [0, 1)",
               FormatField(adam_beta2));
  RequireField(finite_positive(adam_epsilon), caller, "adam_epsilon", "a finite value > 0", FormatField(adam_epsilon));
  RequireField(finite_at_least(anchor_alpha, 0.0), caller, "anchor_alpha", "a finite value >= 0 (0: no anchor)",
               FormatField(anchor_alpha));
}

ConfigFields Td3Config::ToFields() const { return Td3Table().ToFields(*this); }

Td3Config Td3Config::FromFields(const ConfigFields& fields) { return Td3Table().FromFields(fields); }

bool Td3Config::HasField(const std::string& name) { return Td3Table().Has(name); }

void Td3Config::AddFieldsAddedLater(ConfigFields* stored) {
  learning::AddFieldsAddedLater(Td3Config{}.ToFields(), {"anchor_alpha"}, stored);
}

}  // namespace rcdpr::learning
