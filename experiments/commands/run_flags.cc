#include "experiments/commands/run_flags.h"

#include <algorithm>

#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {

std::string CommandText(const CommandLine& line, const std::vector<std::string>& arguments) {
  std::string text = line.command();
  for (const std::string& argument : arguments) text += " " + argument;
  return text;
}

std::vector<std::string> ControllersOfOnly(const CommandLine& line, const ControllerRegistry& registry) {
  std::vector<std::string> controllers;
  for (const std::string& name : line.GetList("only")) {
    if (!registry.Has(name)) {
      throw UsageError(line.command() + ": --only: no controller '" + name +
                       "' (registered: " + Join(registry.Names(), ",") + ")");
    }
    if (std::find(controllers.begin(), controllers.end(), name) != controllers.end()) {
      throw UsageError(line.command() + ": --only: controller '" + name + "' is named twice");
    }
    controllers.push_back(name);
  }
  return controllers;
}

const ProcessGroup* RanksUnlessWorkers(const CommandLine& line) {
  const ProcessGroup* ranks = LaunchedProcessGroup();
  if (ranks != nullptr && line.Given("workers")) {
    throw UsageError(line.command() + ": '--workers' does not apply under MPI: each of the " +
                     std::to_string(ranks->Size()) + " ranks is one worker");
  }
  return ranks;
}

}  // namespace rcdpr::experiments
