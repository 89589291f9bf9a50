#include "learning/td3/td3_config.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

[[noreturn]] void Malformed(const std::string& name, const std::string& text, const char* expected) {
  throw Td3FieldError(name, "Td3Config::FromFields: field '" + name + "' is malformed (expected " + expected +
                                ", got '" + text + "')");
}

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}
std::string Format(int value) { return std::to_string(value); }
std::string Format(int64_t value) { return std::to_string(value); }
std::string Format(uint64_t value) { return std::to_string(value); }
std::string Format(Activation value) { return ActivationName(value); }
template <typename T>
std::string Format(const std::vector<T>& values) {
  std::string text;
  for (size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ",") + Format(values[i]);
  return text;
}

void Parse(const std::string& name, const std::string& text, double* value) {
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE) Malformed(name, text, "a number");
}
void Parse(const std::string& name, const std::string& text, int64_t* value) {
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) Malformed(name, text, "an integer");
  *value = parsed;
}
void Parse(const std::string& name, const std::string& text, int* value) {
  int64_t parsed = 0;
  Parse(name, text, &parsed);
  if (parsed < INT32_MIN || parsed > INT32_MAX) Malformed(name, text, "a 32-bit integer");
  *value = static_cast<int>(parsed);
}
void Parse(const std::string& name, const std::string& text, uint64_t* value) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) Malformed(name, text, "an unsigned integer");
  *value = parsed;
}
void Parse(const std::string& name, const std::string& text, Activation* value) {
  try {
    *value = ParseActivation(text);
  } catch (const std::invalid_argument&) {
    Malformed(name, text, "identity, relu or tanh");
  }
}
template <typename T>
void Parse(const std::string& name, const std::string& text, std::vector<T>* values) {
  values->clear();
  if (text.empty()) return;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    T value{};
    Parse(name, text.substr(begin, comma - begin), &value);
    values->push_back(value);
    if (comma == std::string::npos) return;
    begin = comma + 1;
  }
}

struct Field {
  const char* name;
  std::function<std::string(const Td3Config&)> get;
  std::function<void(const std::string&, Td3Config*)> set;
};

template <typename T>
Field MakeField(const char* name, T Td3Config::*member) {
  return {name, [member](const Td3Config& config) { return Format(config.*member); },
          [name, member](const std::string& text, Td3Config* config) { Parse(name, text, &(config->*member)); }};
}

const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      MakeField("actor_hidden_sizes", &Td3Config::actor_hidden_sizes),
      MakeField("critic_hidden_sizes", &Td3Config::critic_hidden_sizes),
      MakeField("actor_hidden_activation", &Td3Config::actor_hidden_activation),
      MakeField("critic_hidden_activation", &Td3Config::critic_hidden_activation),
      MakeField("discount", &Td3Config::discount),
      MakeField("tau", &Td3Config::tau),
      MakeField("policy_noise", &Td3Config::policy_noise),
      MakeField("noise_clip", &Td3Config::noise_clip),
      MakeField("policy_delay", &Td3Config::policy_delay),
      MakeField("exploration_noise", &Td3Config::exploration_noise),
      MakeField("actor_learning_rate", &Td3Config::actor_learning_rate),
      MakeField("critic_learning_rate", &Td3Config::critic_learning_rate),
      MakeField("adam_beta1", &Td3Config::adam_beta1),
      MakeField("adam_beta2", &Td3Config::adam_beta2),
      MakeField("adam_epsilon", &Td3Config::adam_epsilon),
      MakeField("batch_size", &Td3Config::batch_size),
      MakeField("buffer_capacity", &Td3Config::buffer_capacity),
      MakeField("warmup_steps", &Td3Config::warmup_steps),
      MakeField("episodes", &Td3Config::episodes),
      MakeField("max_env_steps", &Td3Config::max_env_steps),
      MakeField("updates_per_step", &Td3Config::updates_per_step),
      MakeField("evaluation_period_steps", &Td3Config::evaluation_period_steps),
      MakeField("evaluation_seeds", &Td3Config::evaluation_seeds),
      MakeField("seed", &Td3Config::seed),
  };
  return fields;
}

void Require(bool condition, const char* field, const std::string& expectation, const std::string& got) {
  if (!condition) {
    throw Td3FieldError(field, std::string("Td3Config::Validate: ") + field + " is invalid (expected " + expectation +
                                   ", got " + got + ")");
  }
}

}  // namespace

Td3Config Td3Config::FromTableI(const std::string& agent) {
  struct Row {
    int episodes;
    double critic_learning_rate;
    double actor_learning_rate;
    int buffer_capacity;
    int batch_size;
  };
  static const std::map<std::string, Row> kTableI = {
      {"tau", {500, 1e-3, 1e-3, 10000, 512}},
      {"end-to-end", {5000, 1e-3, 1e-3, 100000, 2048}},
      {"slider", {500, 1e-3, 1e-5, 50000, 1024}},
      {"tension", {1000, 1e-3, 1e-5, 50000, 2048}},
  };
  const auto row = kTableI.find(agent);
  if (row == kTableI.end()) {
    throw std::invalid_argument("Td3Config::FromTableI: unknown agent '" + agent +
                                "' (expected one of tau, end-to-end, slider, tension)");
  }
  Td3Config config;
  config.episodes = row->second.episodes;
  config.critic_learning_rate = row->second.critic_learning_rate;
  config.actor_learning_rate = row->second.actor_learning_rate;
  config.buffer_capacity = row->second.buffer_capacity;
  config.batch_size = row->second.batch_size;
  return config;
}

void Td3Config::Validate() const {
  // Ranges of the integer fields: each far beyond what Table I or the TD3 reference uses (64-64 or
  // 256-256 networks, batches up to 2048, buffers up to 10^6, 5000 episodes), and small enough that
  // a typo cannot ask for an allocation beyond the machine (a 10^7-transition buffer of the rCDPR's
  // observations is about 2 GB) or a run of years.
  constexpr int kMaxHiddenLayers = 8;
  constexpr int kMaxLayerSize = 4096;
  constexpr int kMaxPolicyDelay = 1000;
  constexpr int kMaxBatchSize = 65536;
  constexpr int kMaxBufferCapacity = 10000000;
  constexpr int64_t kMaxSteps = 10000000000;  // 10^10 environment steps
  constexpr int kMaxEpisodes = 1000000;
  constexpr int kMaxUpdatesPerStep = 100;
  constexpr size_t kMaxEvaluationSeeds = 1000;
  const auto sizes_in_range = [](const std::vector<int>& sizes) {
    if (sizes.size() > static_cast<size_t>(kMaxHiddenLayers)) return false;
    for (int size : sizes) {
      if (size < 1 || size > kMaxLayerSize) return false;
    }
    return true;
  };
  const auto range = [](int64_t low, int64_t high) {
    return "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  };
  const std::string sizes_expectation =
      "at most " + std::to_string(kMaxHiddenLayers) + " sizes in [1, " + std::to_string(kMaxLayerSize) + "]";
  Require(sizes_in_range(actor_hidden_sizes), "actor_hidden_sizes", sizes_expectation, Format(actor_hidden_sizes));
  Require(sizes_in_range(critic_hidden_sizes), "critic_hidden_sizes", sizes_expectation, Format(critic_hidden_sizes));
  Require(discount >= 0.0 && discount <= 1.0, "discount", "a value in [0, 1]", Format(discount));
  Require(tau > 0.0 && tau <= 1.0, "tau", "a value in (0, 1]", Format(tau));
  Require(policy_noise >= 0.0 && std::isfinite(policy_noise), "policy_noise", "a finite value >= 0", Format(policy_noise));
  Require(noise_clip >= 0.0 && std::isfinite(noise_clip), "noise_clip", "a finite value >= 0", Format(noise_clip));
  Require(policy_delay >= 1 && policy_delay <= kMaxPolicyDelay, "policy_delay", range(1, kMaxPolicyDelay),
          Format(policy_delay));
  Require(exploration_noise >= 0.0 && std::isfinite(exploration_noise), "exploration_noise", "a finite value >= 0",
          Format(exploration_noise));
  Require(actor_learning_rate > 0.0 && std::isfinite(actor_learning_rate), "actor_learning_rate", "a finite value > 0",
          Format(actor_learning_rate));
  Require(critic_learning_rate > 0.0 && std::isfinite(critic_learning_rate), "critic_learning_rate",
          "a finite value > 0", Format(critic_learning_rate));
  Require(adam_beta1 >= 0.0 && adam_beta1 < 1.0, "adam_beta1", "a value in [0, 1)", Format(adam_beta1));
  Require(adam_beta2 >= 0.0 && adam_beta2 < 1.0, "adam_beta2", "a value in [0, 1)", Format(adam_beta2));
  Require(adam_epsilon > 0.0 && std::isfinite(adam_epsilon), "adam_epsilon", "a finite value > 0", Format(adam_epsilon));
  Require(batch_size >= 1 && batch_size <= kMaxBatchSize, "batch_size", range(1, kMaxBatchSize), Format(batch_size));
  Require(buffer_capacity >= 1 && buffer_capacity <= kMaxBufferCapacity, "buffer_capacity",
          range(1, kMaxBufferCapacity), Format(buffer_capacity));
  Require(warmup_steps >= 0 && warmup_steps <= kMaxSteps, "warmup_steps", range(0, kMaxSteps), Format(warmup_steps));
  Require(episodes >= 0 && episodes <= kMaxEpisodes, "episodes", range(0, kMaxEpisodes), Format(episodes));
  Require(max_env_steps >= 0 && max_env_steps <= kMaxSteps, "max_env_steps", range(0, kMaxSteps) + " (0: no limit)",
          Format(max_env_steps));
  Require(updates_per_step >= 0 && updates_per_step <= kMaxUpdatesPerStep, "updates_per_step",
          range(0, kMaxUpdatesPerStep), Format(updates_per_step));
  Require(evaluation_period_steps >= 0 && evaluation_period_steps <= kMaxSteps, "evaluation_period_steps",
          range(0, kMaxSteps) + " (0: never)", Format(evaluation_period_steps));
  Require(evaluation_seeds.size() <= kMaxEvaluationSeeds, "evaluation_seeds",
          "at most " + std::to_string(kMaxEvaluationSeeds) + " seeds", std::to_string(evaluation_seeds.size()) + " seeds");
  Require(evaluation_period_steps == 0 || !evaluation_seeds.empty(), "evaluation_seeds",
          "at least one seed when evaluation_period_steps > 0", "none");
}

std::vector<std::pair<std::string, std::string>> Td3Config::ToFields() const {
  std::vector<std::pair<std::string, std::string>> fields;
  for (const Field& field : Fields()) fields.emplace_back(field.name, field.get(*this));
  return fields;
}

Td3Config Td3Config::FromFields(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::map<std::string, const Field*> by_name;
  for (const Field& field : Fields()) by_name[field.name] = &field;
  Td3Config config;
  std::set<std::string> seen;
  for (const auto& [name, text] : fields) {
    const auto field = by_name.find(name);
    if (field == by_name.end()) throw std::invalid_argument("Td3Config::FromFields: unknown field '" + name + "'");
    if (!seen.insert(name).second) throw std::invalid_argument("Td3Config::FromFields: field '" + name + "' given twice");
    field->second->set(text, &config);
  }
  for (const Field& field : Fields()) {
    if (seen.count(field.name) == 0) {
      throw std::invalid_argument(std::string("Td3Config::FromFields: missing field '") + field.name + "'");
    }
  }
  return config;
}

}  // namespace rcdpr::learning
