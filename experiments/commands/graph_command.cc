#include "experiments/commands/graph_command.h"

#include <iostream>

#include "cdpr/closed_loop/closed_loop.h"
#include "experiments/commands/command_line.h"
#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/controller_resources.h"

namespace rcdpr::experiments {

int RunGraphCommand(const std::string& program, const ControllerRegistry& registry,
                    const std::vector<std::string>& arguments) {
  CommandLine line(
      program + " graph",
      "Prints the closed-loop rCDPR diagram of a controller as GraphViz text (slider priors as the\n"
      "online block); render it with: " +
          program + " graph | dot -Tsvg > loop.svg",
      {{"config", "FILE", "robot configuration (YAML)", ShippedPath("config/default.yaml")},
       {"controller", "NAME", "a registered controller", registry.Has("computed-torque") ? "computed-torque" : ""},
       {"policies", "DIR",
        "trained policies of learned controllers (of a folder of seed-<n> folders: the lowest seed's)",
        ShippedPath("policies")}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const std::string name = line.Get("controller");
  if (!registry.Has(name)) throw UsageError(line.command() + ": --controller: no controller '" + name + "'");
  const ControllerDefinition& controller = registry.Get(name);
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  const TrainedActors actors = TrainedActors::Load(line.Get("policies"), {&controller}, config);
  const ControllerResources resources(config, controller, actors, nullptr);
  const cdpr::ClosedLoop loop(config.cdpr, controller.make_blocks(resources));
  std::cout << loop.diagram().GetGraphvizString();
  return 0;
}

}  // namespace rcdpr::experiments
