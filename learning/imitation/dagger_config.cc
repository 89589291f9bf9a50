#include "learning/imitation/dagger_config.h"

#include <cmath>
#include <string>

namespace rcdpr::learning {
namespace {

const FieldTable<DaggerConfig>& DaggerTable() {
  static const FieldTable<DaggerConfig> table = FieldTable<DaggerConfig>("DaggerConfig::FromFields")
                                                    .Add("rounds", &DaggerConfig::rounds)
                                                    .Add("episodes_per_round", &DaggerConfig::episodes_per_round)
                                                    .Add("first_teacher_share", &DaggerConfig::first_teacher_share)
                                                    .Add("teacher_share_decay", &DaggerConfig::teacher_share_decay)
                                                    .Add("epochs_per_round", &DaggerConfig::epochs_per_round)
                                                    .Add("batch_size", &DaggerConfig::batch_size)
                                                    .Add("max_samples", &DaggerConfig::max_samples)
                                                    .Add("hidden_sizes", &DaggerConfig::hidden_sizes)
                                                    .Add("hidden_activation", &DaggerConfig::hidden_activation)
                                                    .Add("learning_rate", &DaggerConfig::learning_rate)
                                                    .Add("learning_rate_decay", &DaggerConfig::learning_rate_decay)
                                                    .Add("adam_beta1", &DaggerConfig::adam_beta1)
                                                    .Add("adam_beta2", &DaggerConfig::adam_beta2)
                                                    .Add("adam_epsilon", &DaggerConfig::adam_epsilon)
                                                    .Add("evaluation_seeds", &DaggerConfig::evaluation_seeds)
                                                    .Add("seed", &DaggerConfig::seed);
  return table;
}

}  // namespace

void DaggerConfig::Validate() const {
  constexpr int kMaxHiddenLayers = 8;
  constexpr int kMaxLayerSize = 4096;
  const std::string caller = "DaggerConfig::Validate";
  using internal::FormatField;
  const auto finite_positive = [](double value) { return value > 0.0 && std::isfinite(value); };
  RequireField(rounds >= 1 && rounds <= 10000, caller, "rounds", "an integer in [1, 10000]", FormatField(rounds));
  RequireField(episodes_per_round >= 1 && episodes_per_round <= 1000000, caller, "episodes_per_round",
               "an integer in [1, 1000000]", FormatField(episodes_per_round));
  RequireField(first_teacher_share >= 0.0 && first_teacher_share <= 1.0, caller, "first_teacher_share",
               "a value in [0, 1]", FormatField(first_teacher_share));
  RequireField(teacher_share_decay >= 0.0 && teacher_share_decay <= 1.0, caller, "teacher_share_decay",
               "a value in [0, 1]", FormatField(teacher_share_decay));
  RequireField(epochs_per_round >= 1 && epochs_per_round <= 100000, caller, "epochs_per_round",
               "an integer in [1, 100000]", FormatField(epochs_per_round));
  RequireField(batch_size >= 1 && batch_size <= 65536, caller, "batch_size", "an integer in [1, 65536]",
               FormatField(batch_size));
  RequireField(max_samples >= batch_size && max_samples <= 100000000, caller, "max_samples",
               "an integer in [batch_size, 100000000]", FormatField(max_samples));
  bool sizes_ok = hidden_sizes.size() <= static_cast<size_t>(kMaxHiddenLayers);
  for (int size : hidden_sizes) sizes_ok = sizes_ok && size >= 1 && size <= kMaxLayerSize;
  RequireField(sizes_ok, caller, "hidden_sizes",
               "at most " + std::to_string(kMaxHiddenLayers) + " sizes in [1, " + std::to_string(kMaxLayerSize) + "]",
               FormatField(hidden_sizes));
  RequireField(finite_positive(learning_rate), caller, "learning_rate", "a finite value > 0",
               FormatField(learning_rate));
  RequireField(learning_rate_decay > 0.0 && learning_rate_decay <= 1.0, caller, "learning_rate_decay",
               "a value in (0, 1]", FormatField(learning_rate_decay));
  RequireField(adam_beta1 >= 0.0 && adam_beta1 < 1.0, caller, "adam_beta1", "a value in [0, 1)",
               FormatField(adam_beta1));
  RequireField(adam_beta2 >= 0.0 && adam_beta2 < 1.0, caller, "adam_beta2", "a value in [0, 1)",
               FormatField(adam_beta2));
  RequireField(finite_positive(adam_epsilon), caller, "adam_epsilon", "a finite value > 0", FormatField(adam_epsilon));
  RequireField(!evaluation_seeds.empty(), caller, "evaluation_seeds", "at least one seed", "none");
}

ConfigFields DaggerConfig::ToFields() const { return DaggerTable().ToFields(*this); }

DaggerConfig DaggerConfig::FromFields(const ConfigFields& fields) { return DaggerTable().FromFields(fields); }

bool DaggerConfig::HasField(const std::string& name) { return DaggerTable().Has(name); }

}  // namespace rcdpr::learning
