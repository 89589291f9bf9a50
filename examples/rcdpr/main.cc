// rcdpr: the command-line tool. simulate, graph, train, sweep, compare and animate come from the
// experiments library (the same commands a program of one's own offers with
// experiments::ExperimentMain); prior and convert-policy are the tool's own, listed before train.
#include <algorithm>
#include <vector>

#include "examples/rcdpr/convert_policy_command.h"
#include "examples/rcdpr/prior_command.h"
#include "experiments/built_in_controllers.h"
#include "experiments/experiment_main.h"

int main(int argc, char** argv) {
  using rcdpr::experiments::Subcommand;
  const rcdpr::experiments::ControllerRegistry registry = rcdpr::experiments::BuiltInControllers();
  std::vector<Subcommand> subcommands = rcdpr::experiments::ExperimentSubcommands(registry);
  subcommands.insert(
      std::find_if(subcommands.begin(), subcommands.end(), [](const Subcommand& s) { return s.name == "train"; }),
      {{"prior", "the optimal slider positions (Ipopt) of one desired pose", rcdpr::tool::RunPrior},
       {"convert-policy", "record the robot an older policy file was trained with", rcdpr::tool::RunConvertPolicy}});
  return rcdpr::experiments::RunSubcommands(argc, argv, subcommands);
}
