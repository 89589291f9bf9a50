#include "learning/config/config_fields.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace rcdpr::learning {
namespace internal {
namespace {

[[noreturn]] void Malformed(const std::string& caller, const std::string& name, const std::string& text,
                            const char* expected) {
  throw FieldError(name,
                   caller + ": field '" + name + "' is malformed (expected " + expected + ", got '" + text + "')");
}

}  // namespace

std::string FormatField(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}
std::string FormatField(int value) { return std::to_string(value); }
std::string FormatField(int64_t value) { return std::to_string(value); }
std::string FormatField(uint64_t value) { return std::to_string(value); }
std::string FormatField(Activation value) { return ActivationName(value); }

void ParseField(const std::string& caller, const std::string& name, const std::string& text, double* value) {
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE) Malformed(caller, name, text, "a number");
}

void ParseField(const std::string& caller, const std::string& name, const std::string& text, int64_t* value) {
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) Malformed(caller, name, text, "an integer");
  *value = parsed;
}

void ParseField(const std::string& caller, const std::string& name, const std::string& text, int* value) {
  int64_t parsed = 0;
  ParseField(caller, name, text, &parsed);
  if (parsed < INT32_MIN || parsed > INT32_MAX) Malformed(caller, name, text, "a 32-bit integer");
  *value = static_cast<int>(parsed);
}

void ParseField(const std::string& caller, const std::string& name, const std::string& text, uint64_t* value) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
    Malformed(caller, name, text, "an unsigned integer");
  }
  *value = parsed;
}

void ParseField(const std::string& caller, const std::string& name, const std::string& text, Activation* value) {
  try {
    *value = ParseActivation(text);
  } catch (const std::invalid_argument&) {
    Malformed(caller, name, text, "identity, relu or tanh");
  }
}

}  // namespace internal

void RequireField(bool condition, const std::string& caller, const std::string& field, const std::string& expectation,
                  const std::string& got) {
  if (!condition) {
    throw FieldError(field, caller + ": " + field + " is invalid (expected " + expectation + ", got " + got + ")");
  }
}

void AddFieldsAddedLater(const ConfigFields& defaults, const std::vector<std::string>& added, ConfigFields* stored) {
  for (const std::string& name : added) {
    const auto named = [&name](const auto& field) { return field.first == name; };
    if (std::any_of(stored->begin(), stored->end(), named)) continue;
    const auto found = std::find_if(defaults.begin(), defaults.end(), named);
    if (found == defaults.end()) throw std::logic_error("AddFieldsAddedLater: no default for field '" + name + "'");
    stored->push_back(*found);
  }
}

}  // namespace rcdpr::learning
