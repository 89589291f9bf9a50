#include "experiments/commands/sweep_command.h"

#include <cstdio>
#include <iostream>
#include <thread>

#include "experiments/commands/command_line.h"
#include "experiments/config/shipped_files.h"
#include "experiments/parallel/process_group.h"
#include "experiments/reporting/text_format.h"
#include "experiments/training/sweep.h"

namespace rcdpr::experiments {
namespace {

// "0-4" (a range) or "0,3,7" (a list) of training seeds.
std::vector<std::uint64_t> ParseSeeds(const CommandLine& line) {
  const std::string text = line.Get("seeds");
  const auto fail = [&]() -> std::vector<std::uint64_t> {
    throw UsageError(line.command() + ": '--seeds' expects a range a-b or a list a,b,c of seeds, got '" + text + "'");
  };
  const auto number = [&](const std::string& item) {
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos || item.size() > 9) fail();
    return static_cast<std::uint64_t>(std::stoul(item));
  };
  std::vector<std::uint64_t> seeds;
  const auto dash = text.find('-');
  if (dash != std::string::npos) {
    const std::uint64_t first = number(text.substr(0, dash)), last = number(text.substr(dash + 1));
    if (last < first || last - first >= 1000) fail();
    for (std::uint64_t seed = first; seed <= last; ++seed) seeds.push_back(seed);
    return seeds;
  }
  for (const std::string& item : line.GetList("seeds")) seeds.push_back(number(item));
  return seeds;
}

}  // namespace

int RunSweepCommand(const std::string& program, const std::vector<std::string>& arguments) {
  std::vector<std::string> names;
  for (const SweepTraining& training : SweepTrainings()) names.push_back(training.name);
  const std::string all = Join(names, ",");
  CommandLine line(
      program + " sweep",
      "Trains agents of Table I for several seeds into one folder tree: DIR/seed-<n>/<training>/ holds each\n"
      "run as rcdpr train writes it (and its progress in train.log), DIR/policies/seed-<n>/ the best\n"
      "actors under the names compare reads: rcdpr compare --policies DIR/policies compares across the\n"
      "seeds. The trainings: tau, end-to-end, slider, tension-priors (pi3's tension agent, on the priors)\n"
      "and tension-slider (pi4's, on the same seed's slider agent, which it waits for). Resumable: run it\n"
      "again and finished trainings are kept, interrupted ones continue from their checkpoints.\n"
      "Prints a line per training as it ends, with the sweep's ETA. Under mpirun (or srun) the trainings\n"
      "are spread over the ranks, one at a time each (a seed's slider and tension-slider on one rank),\n"
      "each rank printing its own lines, and rank 0 gathers the policies when all have ended.",
      {{"out", "DIR", "output folder (created if needed)", "", true},
       {"seeds", "LIST", "training seeds: a range 0-4 or a list 0,3,7", "0-2"},
       {"trainings", "LIST", "comma-separated, of " + all, all},
       {"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"parallel", "N", "trainings at a time (0: one per core)", "0"},
       {"episodes", "N", "episodes of every training (default: Table I, or the configuration)", ""}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  SweepSpec spec;
  spec.trainings = line.GetList("trainings");
  spec.seeds = ParseSeeds(line);
  spec.out_dir = line.Get("out");
  spec.config_path = line.Get("config");
  spec.parallel = static_cast<int>(line.GetInt("parallel", 0, 64));
  if (line.Has("episodes")) spec.episodes = static_cast<int>(line.GetInt("episodes", 1, 1000000));
  spec.ranks = LaunchedProcessGroup();
  if (spec.ranks != nullptr && line.Given("parallel")) {
    throw UsageError(line.command() + ": '--parallel' does not apply under MPI: each of the " +
                     std::to_string(spec.ranks->Size()) + " ranks trains one job at a time");
  }
  if (spec.parallel == 0) spec.parallel = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    PlanSweep(spec);
  } catch (const std::invalid_argument& e) {
    throw UsageError(line.command() + ": " + e.what());
  }
  const ExperimentConfig config = LoadExperimentConfig(spec.config_path);
  const int failed = RunSweep(config, spec, [](const std::string& text) { std::printf("%s\n", text.c_str()); });
  if (failed > 0 && spec.ranks != nullptr && !spec.ranks->IsRoot()) return 1;  // rank 0 says so
  if (failed > 0) {
    std::fprintf(stderr, "%s: %d training(s) failed; their train.log says why\n", line.command().c_str(), failed);
    return 1;
  }
  return 0;
}

}  // namespace rcdpr::experiments
