#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// A configuration as (name, value) text pairs in a fixed order, exact for every value (doubles
// with 17 significant digits): how checkpoints, training records and configuration files carry
// the settings of an algorithm or of a training loop.
using ConfigFields = std::vector<std::pair<std::string, std::string>>;

// A configuration field is invalid (Validate) or malformed (FromFields); field() names it.
class FieldError : public std::invalid_argument {
 public:
  FieldError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

namespace internal {

// Exact text of each field type, and its inverse (which throws FieldError naming `name` and what
// was expected, e.g. "an integer", "identity, relu or tanh").
std::string FormatField(double value);
std::string FormatField(int value);
std::string FormatField(int64_t value);
std::string FormatField(uint64_t value);
std::string FormatField(Activation value);
template <typename T>
std::string FormatField(const std::vector<T>& values) {
  std::string text;
  for (size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ",") + FormatField(values[i]);
  return text;
}
void ParseField(const std::string& caller, const std::string& name, const std::string& text, double* value);
void ParseField(const std::string& caller, const std::string& name, const std::string& text, int64_t* value);
void ParseField(const std::string& caller, const std::string& name, const std::string& text, int* value);
void ParseField(const std::string& caller, const std::string& name, const std::string& text, uint64_t* value);
void ParseField(const std::string& caller, const std::string& name, const std::string& text, Activation* value);
template <typename T>
void ParseField(const std::string& caller, const std::string& name, const std::string& text, std::vector<T>* values) {
  values->clear();
  if (text.empty()) return;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    T value{};
    ParseField(caller, name, text.substr(begin, comma - begin), &value);
    values->push_back(value);
    if (comma == std::string::npos) return;
    begin = comma + 1;
  }
}

}  // namespace internal

// The table of a configuration struct's fields: ToFields writes them in the table's order,
// FromFields reads them back, requiring each once. `caller` names the struct in errors
// ("Td3Config::FromFields: ...").
template <typename Config>
class FieldTable {
 public:
  struct Field {
    std::string name;
    std::function<std::string(const Config&)> get;
    std::function<void(const std::string&, Config*)> set;
  };

  explicit FieldTable(std::string caller) : caller_(std::move(caller)) {}

  template <typename T>
  FieldTable& Add(const std::string& name, T Config::*member) {
    const std::string caller = caller_;
    fields_.push_back({name, [member](const Config& config) { return internal::FormatField(config.*member); },
                       [caller, name, member](const std::string& text, Config* config) {
                         internal::ParseField(caller, name, text, &(config->*member));
                       }});
    return *this;
  }

  ConfigFields ToFields(const Config& config) const {
    ConfigFields fields;
    for (const Field& field : fields_) fields.emplace_back(field.name, field.get(config));
    return fields;
  }

  // Throws std::invalid_argument (FieldError for a malformed value) for a missing, unknown or
  // repeated field.
  Config FromFields(const ConfigFields& fields) const {
    Config config;
    std::vector<bool> seen(fields_.size(), false);
    for (const auto& [name, text] : fields) {
      const size_t index = IndexOf(name);
      if (index == fields_.size()) throw std::invalid_argument(caller_ + ": unknown field '" + name + "'");
      if (seen[index]) throw std::invalid_argument(caller_ + ": field '" + name + "' given twice");
      seen[index] = true;
      fields_[index].set(text, &config);
    }
    for (size_t i = 0; i < fields_.size(); ++i) {
      if (!seen[i]) throw std::invalid_argument(caller_ + ": missing field '" + fields_[i].name + "'");
    }
    return config;
  }

  bool Has(const std::string& name) const { return IndexOf(name) != fields_.size(); }

 private:
  size_t IndexOf(const std::string& name) const {
    size_t index = 0;
    while (index < fields_.size() && fields_[index].name != name) ++index;
    return index;
  }

  std::string caller_;
  std::vector<Field> fields_;
};

// Throws FieldError "<caller>: <field> is invalid (expected <expectation>, got <got>)" unless
// `condition`: the one format of Validate's messages.
void RequireField(bool condition, const std::string& caller, const std::string& field, const std::string& expectation,
                  const std::string& got);

// Adds to `stored` (the settings a checkpoint holds) each of the fields `added` that it lacks, with
// its value in `defaults`: settings written before those fields existed were those defaults.
void AddFieldsAddedLater(const ConfigFields& defaults, const std::vector<std::string>& added, ConfigFields* stored);

}  // namespace rcdpr::learning
