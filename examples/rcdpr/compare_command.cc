#include "examples/rcdpr/compare_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "examples/rcdpr/atomic_file.h"
#include "examples/rcdpr/command_line.h"
#include "examples/rcdpr/gnuplot.h"
#include "examples/rcdpr/policy_run.h"
#include "examples/rcdpr/policy_set.h"
#include "examples/rcdpr/tool_config.h"
#include "examples/rcdpr/tool_paths.h"
#include "examples/rcdpr/worker_processes.h"
#include "optim/slider_prior_block.h"

namespace rcdpr::tool {
namespace {

CommandLine MakeCompareCommandLine() {
  return CommandLine(
      "compare",
      "Runs the paper's policies (Fig. 8) and the model-based reference on the same seeded random\n"
      "references, as one closed-loop diagram with the slider and tension blocks swapped:\n"
      "  pi0  Ipopt slider priors + computed torque (model-based reference)\n"
      "  pi1  pi_tau (tensions only, sliders fixed at 0)\n"
      "  pi2  pi_{ls,tau} (end-to-end)\n"
      "  pi3  dpi_tau o dpi*_ls (tension agent on the Ipopt priors)\n"
      "  pi4  dpi_tau o dpi_ls (tension agent on the slider agent)\n"
      "in parallel (worker processes, each with its own Contexts: Debian's sequential MUMPS is not\n"
      "thread-safe, so Ipopt solves run in parallel only in separate processes). pi0 and pi3 share one\n"
      "solve of the priors per reference (they depend on the reference only) and are each charged its\n"
      "CPU time. Prints\n"
      "mean and SD over the references of each metric and the controller blocks' CPU time per control\n"
      "step; writes DIR/summary.csv (one row per policy and reference), DIR/figure8.png (bars with SD)\n"
      "and DIR/trajectory_<policy>.png with its log for the first reference.",
      {{"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"policies", "DIR", "trained policies (" + std::to_string(TrainedPolicies::FileNames().size()) + " files)",
        ShippedPath("policies")},
       {"trajectories", "N", "number of references", "100"},
       {"seed", "N", "seed of the first reference (then +1, +2, ...)", "2000000"},
       {"out", "DIR", "output directory (created if needed)", "out/compare"},
       {"workers", "N", "worker processes (0: one per core)", "0"},
       {"only", "LIST", "comma-separated subset of pi0,pi1,pi2,pi3,pi4", "pi0,pi1,pi2,pi3,pi4"},
       {"no-plot", "", "do not draw the figures", ""}});
}

// Mean and sample standard deviation.
std::pair<double, double> MeanAndSd(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / values.size();
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean);
  return {mean, values.size() > 1 ? std::sqrt(variance / (values.size() - 1)) : 0.0};
}

// The metrics of the comparison table, in order: (CSV column, table heading, value).
std::vector<std::tuple<std::string, std::string, double>> TableColumns(const PolicyRun& run) {
  const diagrams::EpisodeMetrics& m = run.metrics;
  return {{"rmse_mm", "pos RMSE mm", m.position_rmse_mm},
          {"velocity_rmse_mm_per_s", "vel RMSE mm/s", m.velocity_rmse_mm_per_s},
          {"max_error_mm", "max err mm", m.max_position_error_mm},
          {"mean_kappa", "mean kappa", m.mean_kappa},
          {"min_kappa", "min kappa", m.min_kappa},
          {"mean_lambda", "mean lambda", m.mean_lambda},
          {"feasible_share", "kappa>0 share", m.feasible_share},
          {"mean_tension_n", "mean tau N", m.mean_tension_n},
          {"tension_rate_rms_n_per_s", "tau rate N/s", m.tension_rate_rms_n_per_s},
          {"compute_us_per_step", "CPU us/step", run.compute_us_per_step}};
}

// The position of the table column with CSV name `name`.
std::size_t ColumnIndex(const std::string& name) {
  const auto columns = TableColumns(PolicyRun{});
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (std::get<0>(columns[c]) == name) return c;
  }
  throw std::logic_error("compare: no table column '" + name + "'");
}

// Mean and SD over the references of every table column: [policy][column].
using ColumnStatistics = std::vector<std::vector<std::pair<double, double>>>;
ColumnStatistics CalcColumnStatistics(const std::vector<std::vector<PolicyRun>>& runs) {
  const std::size_t columns = TableColumns(PolicyRun{}).size();
  ColumnStatistics statistics(runs.size());
  for (std::size_t p = 0; p < runs.size(); ++p) {
    for (std::size_t c = 0; c < columns; ++c) {
      std::vector<double> values;
      for (const PolicyRun& run : runs[p]) values.push_back(std::get<2>(TableColumns(run)[c]));
      statistics[p].push_back(MeanAndSd(values));
    }
  }
  return statistics;
}

void PlotFigure8(const std::filesystem::path& directory, const std::vector<std::string>& policies,
                 const ColumnStatistics& statistics) {
  // One data block per metric: policy, mean, SD.
  const std::vector<std::pair<std::string, std::string>> panels = {
      {"position RMSE [mm]", "rmse_mm"},           {"mean kappa", "mean_kappa"},
      {"mean lambda", "mean_lambda"},              {"mean tension [N]", "mean_tension_n"},
      {"tension rate RMS [N/s]", "tension_rate_rms_n_per_s"}, {"CPU per control step [us]", "compute_us_per_step"}};
  std::ostringstream data;
  for (const auto& panel : panels) {
    const std::size_t column = ColumnIndex(panel.second);
    for (std::size_t p = 0; p < policies.size(); ++p) {
      const auto [mean, sd] = statistics[p][column];
      data << p << " " << policies[p] << " " << mean << " " << sd << "\n";
    }
    data << "\n\n";
  }
  const std::string data_path = (directory / "figure8.dat.tmp").string();
  WriteFileAtomically(data_path, data.str());
  const std::string png = (directory / "figure8.png").string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1500,850 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set multiplot layout 2,3 title 'rcdpr compare: mean and SD over the references (Fig. 8)'\n"
         << "set style fill solid 0.6\nset boxwidth 0.6\nset grid ytics\nunset key\nset xrange [-0.6:"
         << policies.size() - 0.4 << "]\nset yrange [0:*]\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].second == "compute_us_per_step") script << "set logscale y\nset yrange [*:*]\n";
    script << "set title " << GnuplotQuote(panels[i].first) << "\n"
           << "plot " << GnuplotQuote(data_path) << " index " << i
           << " using 1:3:xtic(2) with boxes lc 'steelblue', '' index " << i
           << " using 1:3:4 with yerrorbars lc 'black' pt 0\n";
  }
  script << "unset multiplot\n";
  RenderWithGnuplot(script.str(), png + ".tmp", png);
  std::filesystem::remove(data_path);
}

}  // namespace

int RunCompare(const std::vector<std::string>& arguments) {
  CommandLine line = MakeCompareCommandLine();
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const ToolConfig config = LoadToolConfig(line.Get("config"));
  const long count = line.GetInt("trajectories");
  if (count < 1) throw UsageError("rcdpr compare: --trajectories must be at least 1");
  long workers = line.GetInt("workers");
  if (workers < 0) throw UsageError("rcdpr compare: --workers must be 0 (one per core) or more");
  const std::uint64_t first_seed = static_cast<std::uint64_t>(line.GetInt("seed"));
  std::vector<std::string> chosen;
  std::vector<const PolicyDefinition*> definitions;
  {
    std::stringstream list(line.Get("only"));
    std::string name;
    while (std::getline(list, name, ',')) {
      const auto& all = PaperPolicies();
      const auto found = std::find_if(all.begin(), all.end(), [&](const auto& d) { return d.name == name; });
      if (found == all.end()) throw UsageError("rcdpr compare: --only takes pi0 ... pi4, got '" + name + "'");
      chosen.push_back(name);
      definitions.push_back(&*found);
    }
    if (chosen.empty()) throw UsageError("rcdpr compare: --only lists no policy");
  }
  const TrainedPolicies policies = TrainedPolicies::Load(line.Get("policies"), chosen);
  const std::filesystem::path directory = line.Get("out");
  std::filesystem::create_directories(directory);
  const bool plots = !line.GetSwitch("no-plot");
  if (plots && !GnuplotAvailable()) {
    std::printf("gnuplot not found: no figures (install gnuplot-nox); the CSV files are complete\n");
  }

  // Each worker process takes every workers-th reference and runs every chosen policy on it.
  std::vector<std::vector<PolicyRun>> runs(chosen.size(), std::vector<PolicyRun>(count));
  struct Record {
    std::int64_t policy, reference;
    PolicyRun run;
  };
  static_assert(std::is_trivially_copyable_v<Record>, "records travel between processes as bytes");
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, count);
  const auto start = std::chrono::steady_clock::now();
  long received = 0;
  RunInWorkerProcesses(
      static_cast<int>(workers),
      [&](int worker, const EmitRecord& emit) {
        optim::InitialPointOptimizer initial_point(systems::CdprModel(config.cdpr.robot), config.prior);
        const diagrams::ClosedLoop probe(config.cdpr, diagrams::ControllerBlocks{}, {true, false});
        for (long t = worker; t < count; t += workers) {
          SharedReference reference(config, probe, first_seed + t, &initial_point);
          for (std::size_t p = 0; p < chosen.size(); ++p) {
            const std::string log_csv =
                t == 0 && plots ? (directory / ("trajectory_" + chosen[p] + ".csv")).string() : "";
            Record record{static_cast<std::int64_t>(p), t, {}};
            try {
              record.run = RunPolicy(chosen[p], *definitions[p], config, policies, &reference, log_csv);
            } catch (const std::exception& e) {
              throw std::runtime_error(chosen[p] + ", reference " + std::to_string(first_seed + t) + ": " + e.what());
            }
            emit(std::string(reinterpret_cast<const char*>(&record), sizeof(record)));
          }
        }
      },
      [&](int, const std::string& bytes) {
        Record record;
        if (bytes.size() != sizeof(record)) throw std::runtime_error("rcdpr compare: a worker sent a malformed record");
        std::memcpy(&record, bytes.data(), sizeof(record));
        runs.at(record.policy).at(record.reference) = record.run;
        ++received;
      });
  if (received != static_cast<long>(chosen.size()) * count) {
    throw std::runtime_error("rcdpr compare: the workers returned " + std::to_string(received) + " of " +
                             std::to_string(static_cast<long>(chosen.size()) * count) + " runs");
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The table: mean +- SD per metric.
  std::printf("%ld references (seeds %llu..%llu), %ld worker processes, %.1f s\n", count,
              static_cast<unsigned long long>(first_seed), static_cast<unsigned long long>(first_seed + count - 1),
              workers, wall_s);
  std::printf("%-6s", "policy");
  for (const auto& column : TableColumns(PolicyRun{})) std::printf(" %19s", std::get<1>(column).c_str());
  std::printf("\n");
  const ColumnStatistics statistics = CalcColumnStatistics(runs);
  for (std::size_t p = 0; p < chosen.size(); ++p) {
    std::printf("%-6s", chosen[p].c_str());
    for (const auto& [mean, sd] : statistics[p]) std::printf(" %9.4g +- %-7.3g", mean, sd);
    std::printf("  %s\n", definitions[p]->description.c_str());
  }
  const std::size_t compute = ColumnIndex("compute_us_per_step");
  const auto mean_compute = [&](std::size_t p) { return statistics[p][compute].first; };
  const auto reference = std::find(chosen.begin(), chosen.end(), "pi0");
  if (reference != chosen.end()) {
    const double pi0 = mean_compute(reference - chosen.begin());
    for (std::size_t p = 0; p < chosen.size(); ++p) {
      if (chosen[p] == "pi0" || mean_compute(p) <= 0.0) continue;
      std::printf("compute time per control step: %s %.3g us, pi0 %.3g us: pi0 / %s = %.0f\n", chosen[p].c_str(),
                  mean_compute(p), pi0, chosen[p].c_str(), pi0 / mean_compute(p));
    }
  }

  std::string csv = "policy,trajectory,seed";
  for (const auto& column : TableColumns(PolicyRun{})) csv += "," + std::get<0>(column);
  csv += "\n";
  for (std::size_t p = 0; p < chosen.size(); ++p) {
    for (long t = 0; t < count; ++t) {
      csv += chosen[p] + "," + std::to_string(t) + "," + std::to_string(first_seed + t);
      for (const auto& column : TableColumns(runs[p][t])) {
        char cell[32];
        std::snprintf(cell, sizeof(cell), ",%.6g", std::get<2>(column));
        csv += cell;
      }
      csv += "\n";
    }
  }
  WriteFileAtomically((directory / "summary.csv").string(), csv);
  std::printf("wrote %s\n", (directory / "summary.csv").string().c_str());
  if (plots && GnuplotAvailable()) {
    PlotFigure8(directory, chosen, statistics);
    std::printf("wrote %s and trajectory_<policy>.png\n", (directory / "figure8.png").string().c_str());
  }
  return 0;
}

}  // namespace rcdpr::tool
