#include "experiments/commands/robustness_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "experiments/commands/command_line.h"
#include "experiments/commands/run_flags.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/parallel/process_group.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/output_folder.h"
#include "experiments/reporting/text_format.h"
#include "experiments/robustness/robustness.h"
#include "experiments/robustness/robustness_report.h"

namespace rcdpr::experiments {
namespace {

CommandLine MakeRobustnessCommandLine(const std::string& command, const ControllerRegistry& registry) {
  return CommandLine(
      command,
      "Runs controllers on the same seeded references with the simulated robot unlike the nominal one\n"
      "that the controllers, the priors and the observations believe: at every level of every axis of a\n"
      "study (a field of the configuration's true_robot section and its levels, or a combined\n"
      "scenario), over every set of trained actors in --policies (the training seeds). Controllers\n"
      "without trained actors run once per reference and level. Prints per axis the mean position RMSE\n"
      "and phi RMS of each controller at each level (95% intervals across the training seeds) with the\n"
      "runs that diverged (position error above learning.max_position_error_m) or failed, and per level\n"
      "whether the best learned controller beats the best model-based one of equal or lower CPU cost:\n"
      "holds / reversed / not distinguishable. Writes DIR/robustness.csv (a row per run),\n"
      "DIR/verdicts.csv and DIR/robustness_<axis>.png. Worker processes, or under mpirun the ranks,\n"
      "share the references out: the same results either way.",
      {{"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"study", "FILE", "the study's axes and scenarios (YAML)", ShippedPath("config/studies/robustness.yaml")},
       {"policies", "DIR", "trained policies: seed-<n> folders, or one folder", ShippedPath("policies")},
       {"trajectories", "N", "number of references", "20"},
       {"seed", "N", "seed of the first reference (then +1, +2, ...)", "3000000"},
       {"out", "DIR", "output directory (created if needed)", "out/robustness"},
       {"workers", "N", "worker processes (0: one per core)", "0"},
       {"only", "LIST", "comma-separated controllers (default: every registered one)", Join(registry.Names(), ",")},
       {"no-plot", "", "do not write the figures", ""}});
}

}  // namespace

int RunRobustnessCommand(const std::string& program, const ControllerRegistry& registry,
                         const std::vector<std::string>& arguments) {
  CommandLine line = MakeRobustnessCommandLine(program + " robustness", registry);
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  RobustnessSpec spec;
  spec.references = static_cast<long>(line.GetInt("trajectories", 1, 1000000));
  spec.workers = static_cast<int>(line.GetInt("workers", 0, 4096));
  spec.first_seed = line.GetUnsigned("seed", UINT64_MAX - 1000000);
  spec.controllers = ControllersOfOnly(line, registry);
  spec.ranks = RanksUnlessWorkers(line);
  const bool root = spec.ranks == nullptr || spec.ranks->IsRoot();
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  spec.study = ReadRobustnessStudy(line.Get("study"), config);
  const std::filesystem::path directory = line.Get("out");
  const bool plots = !line.GetSwitch("no-plot");
  if (root && plots && !GnuplotAvailable()) {
    std::printf("gnuplot not found: no PNG figures (install gnuplot-nox); the CSV files are complete\n");
  }
  const std::vector<PolicySet> sets = FindPolicySets(line.Get("policies"));
  const RobustnessResult result = RunRobustness(registry, config, spec, sets);
  if (!root) return 0;  // rank 0 reports
  const std::vector<RobustnessVerdict> verdicts = EvaluateRobustness(result);
  std::fputs(FormatRobustnessReport(result, verdicts).c_str(), stdout);
  const OutputFolder folder(directory, CommandText(line, arguments),
                            {"robustness.csv", "verdicts.csv", "robustness_*.png", "*.dat.tmp"});
  const std::string runs = (directory / "robustness.csv").string();
  WriteRobustnessCsv(result, runs);
  const std::string verdicts_csv = (directory / "verdicts.csv").string();
  WriteRobustnessVerdictsCsv(result, verdicts, verdicts_csv);
  std::printf("wrote %s and %s\n", runs.c_str(), verdicts_csv.c_str());
  if (plots && GnuplotAvailable()) {
    for (std::size_t a = 0; a < result.study.axes.size(); ++a) PlotRobustnessAxis(result, a, directory.string());
    std::printf("wrote %s\n", (directory / "robustness_<axis>.png").string().c_str());
  }
  folder.Finish();
  return 0;
}

}  // namespace rcdpr::experiments
