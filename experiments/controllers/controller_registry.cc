#include "experiments/controllers/controller_registry.h"

#include <algorithm>
#include <stdexcept>

#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {
namespace {

bool IsValidName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.';
  });
}

}  // namespace

void ControllerRegistry::Register(ControllerDefinition definition) {
  const std::string where = "ControllerRegistry::Register: controller '" + definition.name + "'";
  if (!IsValidName(definition.name)) {
    throw std::invalid_argument(where + ": a name is letters, digits, '-', '_' and '.'");
  }
  if (definition.name == kOpenLoopReplay) {
    throw std::invalid_argument(where + ": the name is reserved for simulate's replay of recorded inputs");
  }
  if (Has(definition.name)) throw std::invalid_argument(where + " is already registered");
  if (definition.description.empty() || definition.description.find('\n') != std::string::npos) {
    throw std::invalid_argument(where + ": needs a one-line description");
  }
  if (!definition.make_blocks) throw std::invalid_argument(where + ": needs a factory (make_blocks)");
  for (const ActorFile& actor : definition.needs.actors) {
    if (actor.file.empty()) throw std::invalid_argument(where + ": an actor without a file name");
  }
  definitions_.push_back(std::move(definition));
}

bool ControllerRegistry::Has(const std::string& name) const {
  return std::any_of(definitions_.begin(), definitions_.end(), [&](const auto& d) { return d.name == name; });
}

const ControllerDefinition& ControllerRegistry::Get(const std::string& name) const {
  for (const ControllerDefinition& definition : definitions_) {
    if (definition.name == name) return definition;
  }
  throw std::invalid_argument("no controller '" + name + "' (registered: " + Join(Names(), ", ") + ")");
}

std::vector<std::string> ControllerRegistry::Names() const {
  std::vector<std::string> names;
  for (const ControllerDefinition& definition : definitions_) names.push_back(definition.name);
  return names;
}

std::vector<std::string> ControllerRegistry::DefaultComparison() const {
  std::vector<std::string> names;
  for (const ControllerDefinition& definition : definitions_) {
    if (definition.compared_by_default) names.push_back(definition.name);
  }
  return names;
}

}  // namespace rcdpr::experiments
