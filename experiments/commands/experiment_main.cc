#include "experiments/commands/experiment_main.h"

#include <cstdio>
#include <filesystem>

#include "experiments/commands/animate_command.h"
#include "experiments/commands/command_line.h"
#include "experiments/commands/compare_command.h"
#include "experiments/commands/convert_policy_command.h"
#include "experiments/commands/graph_command.h"
#include "experiments/commands/prior_command.h"
#include "experiments/commands/robustness_command.h"
#include "experiments/commands/simulate_command.h"
#include "experiments/commands/sweep_command.h"
#include "experiments/commands/train_command.h"

namespace rcdpr::experiments {
namespace {

void PrintUsage(const std::string& program, const std::vector<Subcommand>& subcommands, std::FILE* stream) {
  std::fprintf(stream, "usage: %s <command> [flags]   (%s <command> --help for its flags)\n\ncommands:\n",
               program.c_str(), program.c_str());
  for (const Subcommand& subcommand : subcommands) {
    std::fprintf(stream, "  %-10s %s\n", subcommand.name.c_str(), subcommand.summary.c_str());
  }
}

}  // namespace

std::vector<Subcommand> ExperimentSubcommands(const ControllerRegistry& registry) {
  const ControllerRegistry* controllers = &registry;
  return {
      {"simulate", "run one closed-loop trajectory; CSV, plot and summary",
       [controllers](const std::string& program, const std::vector<std::string>& arguments) {
         return RunSimulateCommand(program, *controllers, arguments);
       }},
      {"graph", "print a controller's closed-loop diagram as GraphViz text",
       [controllers](const std::string& program, const std::vector<std::string>& arguments) {
         return RunGraphCommand(program, *controllers, arguments);
       }},
      {"prior", "the optimal slider positions (Ipopt) of one desired pose", RunPriorCommand},
      {"train", "train one TD3 agent of Table I (tau, end-to-end, slider, tension), or a student of a controller",
       [controllers](const std::string& program, const std::vector<std::string>& arguments) {
         return RunTrainCommand(program, *controllers, arguments);
       }},
      {"sweep", "train several agents and seeds into one folder tree, resumably", RunSweepCommand},
      {"convert-policy", "record the robot an older policy file was trained with", RunConvertPolicyCommand},
      {"compare", "controllers on the same random references: table, CSV, Fig. 8",
       [controllers](const std::string& program, const std::vector<std::string>& arguments) {
         return RunCompareCommand(program, *controllers, arguments);
       }},
      {"robustness", "controllers on a robot unlike their model: levels, verdicts",
       [controllers](const std::string& program, const std::vector<std::string>& arguments) {
         return RunRobustnessCommand(program, *controllers, arguments);
       }},
      {"animate", "an animated, interactive HTML page of closed-loop logs (offline)", RunAnimateCommand},
  };
}

int RunSubcommands(int argc, char** argv, const std::vector<Subcommand>& subcommands) {
  const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "program";
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    PrintUsage(program, subcommands, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  for (const Subcommand& subcommand : subcommands) {
    if (name != subcommand.name) continue;
    try {
      return subcommand.run(program, arguments);
    } catch (const UsageError& e) {
      std::fprintf(stderr, "%s\n(see %s %s --help)\n", e.what(), program.c_str(), subcommand.name.c_str());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s %s: error: %s\n", program.c_str(), subcommand.name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "%s: unknown command '%s'\n", program.c_str(), name.c_str());
  PrintUsage(program, subcommands, stderr);
  return 2;
}

int ExperimentMain(int argc, char** argv, const ControllerRegistry& registry) {
  return RunSubcommands(argc, argv, ExperimentSubcommands(registry));
}

}  // namespace rcdpr::experiments
