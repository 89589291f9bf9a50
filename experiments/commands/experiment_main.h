#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// One command of a program ("simulate", "compare", ...): `run` receives the program's name (for
// messages and usage) and the arguments after the command, and returns the exit status.
struct Subcommand {
  std::string name;
  std::string summary;
  std::function<int(const std::string& program, const std::vector<std::string>& arguments)> run;
};

// simulate, graph, prior, train, sweep, convert-policy, compare and animate over `registry` (which
// must outlive the commands): the commands that an experiment program of one's own offers with the
// same flags, output and files as rcdpr's (prior, train, sweep and convert-policy serve the robot
// and the agents of Table I, whatever the registry).
std::vector<Subcommand> ExperimentSubcommands(const ControllerRegistry& registry);

// The main function of a program made of `subcommands`: `program <command> [flags]`. The program's
// name is argv[0]'s file name. A UsageError prints its message and a pointer to --help and returns
// 2 (so does an unknown or missing command, with the list of commands); any other exception prints
// "<program> <command>: error: <message>" and returns 1.
int RunSubcommands(int argc, char** argv, const std::vector<Subcommand>& subcommands);

// A program of one's own with the controllers of `registry`, e.g.
//   int main(int argc, char** argv) {
//     experiments::ControllerRegistry registry = experiments::BuiltInControllers();
//     registry.Register({"my_pd", "PD + minimum-norm tensions", {}, MakeMyPdBlocks});
//     return experiments::ExperimentMain(argc, argv, registry);
//   }
// then `my_program compare --only pi0,my_pd` or `my_program simulate --controller my_pd --out DIR`.
int ExperimentMain(int argc, char** argv, const ControllerRegistry& registry);

}  // namespace rcdpr::experiments
