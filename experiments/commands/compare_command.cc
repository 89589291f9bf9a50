#include "experiments/commands/compare_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "experiments/animation/animation_page.h"
#include "experiments/commands/command_line.h"
#include "experiments/commands/run_flags.h"
#include "experiments/comparison/comparison.h"
#include "experiments/comparison/comparison_report.h"
#include "experiments/comparison/paper_claims.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/parallel/process_group.h"
#include "experiments/reporting/closed_loop_log.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/output_folder.h"
#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {
namespace {

// The files a compare run writes (output_folder.h), with gnuplot's data files of one cut off.
std::vector<std::string> CompareOutputs() {
  return {"summary.csv",       "claims.csv",       "figure8.png",      "figure8.dat.tmp",
          "trajectories.html", "trajectory_*.csv", "trajectory_*.png", "*.geometry.tmp"};
}

CommandLine MakeCompareCommandLine(const std::string& command, const ControllerRegistry& registry) {
  std::string controllers;
  for (const ControllerDefinition& definition : registry.definitions()) {
    std::string name = "  " + definition.name;
    name.resize(std::max<std::size_t>(name.size() + 1, 7), ' ');
    controllers += name + definition.description + (definition.compared_by_default ? "" : " (only with --only)") + "\n";
  }
  return CommandLine(
      command,
      "Runs controllers on the same seeded random references, each as one closed-loop diagram with its\n"
      "slider and tension blocks in the slots (Fig. 8 of the paper for pi0-pi4):\n" +
          controllers +
          "in parallel (worker processes, each with its own Contexts: Debian's sequential MUMPS is not\n"
          "thread-safe, so Ipopt solves run in parallel only in separate processes). Controllers that use\n"
          "the slider priors share one solve of them per reference (they depend on the reference only) and\n"
          "are each charged its CPU time. Prints mean and SD over the references of each metric and the\n"
          "controller blocks' CPU time per control step; writes DIR/summary.csv (one row per controller and\n"
          "reference), DIR/figure8.png (bars with SD), DIR/trajectory_<controller>.png with its log for\n"
          "the first reference, and DIR/trajectories.html, every controller on that reference animated (as\n"
          "animate draws them; --no-plot: none of the figures, logs or page). Under mpirun (or srun) the\n"
          "references are spread over the ranks instead, one worker each, and rank 0 writes the output:\n"
          "the same results as a local run.",
      {{"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"policies", "DIR", "trained policies (the files the controllers declare)", ShippedPath("policies")},
       {"trajectories", "N", "number of references", "100"},
       {"seed", "N", "seed of the first reference (then +1, +2, ...)", "2000000"},
       {"out", "DIR", "output directory (created if needed)", "out/compare"},
       {"workers", "N", "worker processes (0: one per core)", "0"},
       {"only", "LIST", "comma-separated controllers, in table order", Join(registry.DefaultComparison(), ",")},
       {"baseline", "NAME", "the controller whose compute time the others' is compared with", "pi0"},
       {"no-plot", "", "do not write the figures, the first reference's logs and trajectories.html", ""}});
}

}  // namespace

int RunCompareCommand(const std::string& program, const ControllerRegistry& registry,
                      const std::vector<std::string>& arguments) {
  CommandLine line = MakeCompareCommandLine(program + " compare", registry);
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const std::string& command = line.command();
  ComparisonSpec spec;
  spec.references = static_cast<long>(line.GetInt("trajectories", 1, 1000000));
  spec.workers = static_cast<int>(line.GetInt("workers", 0, 4096));
  spec.first_seed = line.GetUnsigned("seed", UINT64_MAX - 1000000);
  spec.controllers = ControllersOfOnly(line, registry);
  const std::string baseline = line.Get("baseline");
  if (line.Given("baseline") &&
      std::find(spec.controllers.begin(), spec.controllers.end(), baseline) == spec.controllers.end()) {
    throw UsageError(command + ": --baseline: '" + baseline + "' is not one of the compared controllers (" +
                     Join(spec.controllers, ",") + ")");
  }
  spec.policies_dir = line.Get("policies");
  spec.figure_title_prefix = command;
  spec.ranks = RanksUnlessWorkers(line);
  const bool root = spec.ranks == nullptr || spec.ranks->IsRoot();
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  const std::filesystem::path directory = line.Get("out");
  const bool plots = !line.GetSwitch("no-plot");
  if (plots) spec.trajectory_dir = directory.string();
  if (root && plots && !GnuplotAvailable()) {
    std::printf("gnuplot not found: no PNG figures (install gnuplot-nox); the CSV files and the page are complete\n");
  }
  const std::vector<PolicySet> sets = FindPolicySets(spec.policies_dir);
  std::optional<OutputFolder> folder;  // rank 0's, claimed before the first trajectory log is written
  if (root) folder.emplace(directory, CommandText(line, arguments), CompareOutputs());
  const std::vector<ComparisonResult> per_seed = RunComparisons(registry, config, spec, sets);
  if (!root) return 0;  // rank 0 reports
  const ComparisonResult& result = per_seed.front();
  std::vector<std::vector<double>> means(result.controllers.size()), errors(result.controllers.size());
  std::string caption;
  if (per_seed.size() == 1) {
    const ComparisonStatistics statistics = CalcComparisonStatistics(result);
    std::fputs(FormatComparisonTable(result, statistics, baseline).c_str(), stdout);
    for (std::size_t c = 0; c < statistics.size(); ++c) {
      for (const ColumnStatistics& s : statistics[c]) {
        means[c].push_back(s.mean);
        errors[c].push_back(s.sd);
      }
    }
    caption = "mean and SD over the references";
  } else {
    const SeededStatistics statistics = CalcSeededStatistics(per_seed);
    std::fputs(FormatSeededComparisonTable(per_seed, statistics, baseline).c_str(), stdout);
    for (std::size_t c = 0; c < statistics.size(); ++c) {
      for (const MeanInterval& s : statistics[c]) {
        means[c].push_back(s.mean);
        errors[c].push_back(s.half_width);
      }
    }
    caption = "mean over " + std::to_string(per_seed.size()) + " training seeds and 95% interval";
  }
  const std::vector<ClaimVerdict> verdicts = EvaluateClaims(per_seed, ComparisonClaims());
  std::fputs(FormatClaimVerdicts(verdicts).c_str(), stdout);
  const std::string summary = (directory / "summary.csv").string();
  WriteComparisonCsv(per_seed, summary);
  std::printf("wrote %s\n", summary.c_str());
  if (!verdicts.empty()) {
    const std::string claims = (directory / "claims.csv").string();
    WriteClaimVerdictsCsv(verdicts, claims);
    std::printf("wrote %s\n", claims.c_str());
  }
  if (plots && GnuplotAvailable()) {
    PlotFigure8(result.controllers, means, errors, caption, directory.string());
    std::printf("wrote %s and trajectory_<policy>.png\n", (directory / "figure8.png").string().c_str());
  }
  if (plots) {
    AnimationPage page(cdpr::CdprModel(config.cdpr.robot),
                       command + ": the first reference (seed " + std::to_string(result.seeds.front()) + ")");
    for (std::size_t c = 0; c < result.controllers.size(); ++c) {
      const std::string log_csv = (directory / ("trajectory_" + result.controllers[c] + ".csv")).string();
      page.AddRun(result.controllers[c], ReadClosedLoopLog(log_csv, config.cdpr), result.descriptions[c]);
    }
    const std::string html = (directory / "trajectories.html").string();
    page.Write(html);
    std::printf("wrote %s\n", html.c_str());
  }
  folder->Finish();
  return 0;
}

}  // namespace rcdpr::experiments
