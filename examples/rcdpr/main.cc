// rcdpr: the command-line tool. Each subcommand lives in its own *_command.cc.
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "examples/rcdpr/command_line.h"
#include "examples/rcdpr/compare_command.h"
#include "examples/rcdpr/graph_command.h"
#include "examples/rcdpr/prior_command.h"
#include "examples/rcdpr/simulate_command.h"
#include "examples/rcdpr/train_command.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  std::function<int(const std::vector<std::string>&)> run;
};

const std::vector<Subcommand>& Subcommands() {
  static const std::vector<Subcommand> subcommands = {
      {"simulate", "run one closed-loop trajectory; CSV, plot and summary", rcdpr::tool::RunSimulate},
      {"graph", "print the closed-loop diagram as GraphViz text", rcdpr::tool::RunGraph},
      {"prior", "the optimal slider positions (Ipopt) of one desired pose", rcdpr::tool::RunPrior},
      {"train", "train one TD3 agent of Table I (tau, end-to-end, slider, tension)", rcdpr::tool::RunTrain},
      {"compare", "pi0-pi4 on the same random references: table, CSV, Fig. 8", rcdpr::tool::RunCompare},
  };
  return subcommands;
}

void PrintUsage() {
  std::printf("usage: rcdpr <command> [flags]   (rcdpr <command> --help for its flags)\n\ncommands:\n");
  for (const auto& subcommand : Subcommands()) std::printf("  %-10s %s\n", subcommand.name, subcommand.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    PrintUsage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  for (const auto& subcommand : Subcommands()) {
    if (name != subcommand.name) continue;
    try {
      return subcommand.run(arguments);
    } catch (const rcdpr::tool::UsageError& e) {
      std::fprintf(stderr, "%s\n(see rcdpr %s --help)\n", e.what(), subcommand.name);
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rcdpr %s: error: %s\n", subcommand.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "rcdpr: unknown command '%s'\n", name.c_str());
  PrintUsage();
  return 2;
}
