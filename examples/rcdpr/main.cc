// rcdpr: the command-line tool. simulate, graph, prior, train, sweep, compare and animate come from
// the experiments library (the same commands a program of one's own offers with
// experiments::ExperimentMain); convert-policy, for policy files of the first stage, is the tool's
// own, listed before compare.
#include <algorithm>
#include <vector>

#include "examples/rcdpr/convert_policy_command.h"
#include "experiments/built_in_controllers.h"
#include "experiments/experiment_main.h"

int main(int argc, char** argv) {
  using rcdpr::experiments::Subcommand;
  const rcdpr::experiments::ControllerRegistry registry = rcdpr::experiments::BuiltInControllers();
  std::vector<Subcommand> subcommands = rcdpr::experiments::ExperimentSubcommands(registry);
  subcommands.insert(
      std::find_if(subcommands.begin(), subcommands.end(), [](const Subcommand& s) { return s.name == "compare"; }),
      {"convert-policy", "record the robot an older policy file was trained with", rcdpr::tool::RunConvertPolicy});
  return rcdpr::experiments::RunSubcommands(argc, argv, subcommands);
}
