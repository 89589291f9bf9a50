#include "experiments/comparison/comparison_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/text_format.h"
#include "systems/io/atomic_file.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

ColumnStatistics MeanAndSd(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / values.size();
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean);
  return {mean, values.size() > 1 ? std::sqrt(variance / (values.size() - 1)) : 0.0};
}

}  // namespace

ComparisonStatistics CalcComparisonStatistics(const ComparisonResult& result) {
  const auto& columns = RunColumns();
  ComparisonStatistics statistics(result.runs.size());
  for (std::size_t c = 0; c < result.runs.size(); ++c) {
    for (const RunColumn& column : columns) {
      std::vector<double> values;
      for (const ControllerRun& run : result.runs[c]) values.push_back(column.value(run));
      statistics[c].push_back(MeanAndSd(values));
    }
  }
  return statistics;
}

namespace {

const char* WorkersNoun(const ComparisonResult& result) { return result.on_ranks ? "MPI ranks" : "worker processes"; }

// The table: a first line, a heading per column, per controller "value +- spread" of each column
// and its description, then the compute-time ratios of `baseline` to the others.
std::string FormatTable(const std::string& first_line, const std::vector<std::string>& controllers,
                        const std::vector<std::string>& descriptions,
                        const std::vector<std::vector<std::pair<double, double>>>& cells, const std::string& baseline) {
  int width = 6;
  for (const std::string& name : controllers) width = std::max(width, static_cast<int>(name.size()));
  std::string text = first_line;
  text += StringPrintf("%-*s", width, "policy");
  for (const RunColumn& column : RunColumns()) text += StringPrintf(" %19s", column.heading.c_str());
  text += "\n";
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    text += StringPrintf("%-*s", width, controllers[c].c_str());
    for (const auto& [value, spread] : cells[c]) text += StringPrintf(" %9.4g +- %-7.3g", value, spread);
    text += "  " + descriptions[c] + "\n";
  }
  const std::size_t compute = RunColumnIndex("compute_us_per_step");
  const auto found = std::find(controllers.begin(), controllers.end(), baseline);
  if (found != controllers.end()) {
    const double reference = cells[found - controllers.begin()][compute].first;
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      const double mean = cells[c][compute].first;
      if (controllers[c] == baseline || mean <= 0.0) continue;
      const char* name = controllers[c].c_str();
      text += StringPrintf("compute time per control step: %s %.3g us, %s %.3g us: %s / %s = %.0f\n", name, mean,
                           baseline.c_str(), reference, baseline.c_str(), name, reference / mean);
    }
  }
  return text;
}

}  // namespace

std::string FormatComparisonTable(const ComparisonResult& result, const ComparisonStatistics& statistics,
                                  const std::string& baseline) {
  std::vector<std::vector<std::pair<double, double>>> cells(statistics.size());
  for (std::size_t c = 0; c < statistics.size(); ++c) {
    for (const ColumnStatistics& s : statistics[c]) cells[c].emplace_back(s.mean, s.sd);
  }
  const std::string first_line = StringPrintf("%zu references (seeds %llu..%llu), %d %s, %.1f s\n", result.seeds.size(),
                                              static_cast<unsigned long long>(result.seeds.front()),
                                              static_cast<unsigned long long>(result.seeds.back()), result.workers,
                                              WorkersNoun(result), result.wall_time_s);
  return FormatTable(first_line, result.controllers, result.descriptions, cells, baseline);
}

SeededStatistics CalcSeededStatistics(const std::vector<ComparisonResult>& per_seed) {
  const auto& columns = RunColumns();
  SeededStatistics statistics;
  if (per_seed.empty()) return statistics;
  statistics.resize(per_seed.front().controllers.size());
  for (std::size_t c = 0; c < statistics.size(); ++c) {
    for (const RunColumn& column : columns) {
      std::vector<double> means;
      for (const ComparisonResult& result : per_seed) {
        double sum = 0.0;
        for (const ControllerRun& run : result.runs[c]) sum += column.value(run);
        means.push_back(sum / static_cast<double>(result.runs[c].size()));
      }
      statistics[c].push_back(CalcMeanInterval(means));
    }
  }
  return statistics;
}

std::string FormatSeededComparisonTable(const std::vector<ComparisonResult>& per_seed,
                                        const SeededStatistics& statistics, const std::string& baseline) {
  const ComparisonResult& first = per_seed.front();
  std::vector<std::string> labels;
  double wall_s = 0.0;
  for (const ComparisonResult& result : per_seed) {
    labels.push_back(result.policy_set);
    wall_s += result.wall_time_s;
  }
  std::vector<std::vector<std::pair<double, double>>> cells(statistics.size());
  for (std::size_t c = 0; c < statistics.size(); ++c) {
    for (const MeanInterval& s : statistics[c]) cells[c].emplace_back(s.mean, s.half_width);
  }
  const std::string first_line = StringPrintf(
      "%zu references (seeds %llu..%llu) x %zu training seeds (%s), %d %s, %.1f s\n"
      "mean over the training seeds of the mean over the references +- 95%% confidence half-width across the "
      "seeds\n",
      first.seeds.size(), static_cast<unsigned long long>(first.seeds.front()),
      static_cast<unsigned long long>(first.seeds.back()), per_seed.size(), Join(labels, ", ").c_str(), first.workers,
      WorkersNoun(first), wall_s);
  return FormatTable(first_line, first.controllers, first.descriptions, cells, baseline);
}

void WriteComparisonCsv(const std::vector<ComparisonResult>& per_seed, const std::string& path) {
  std::vector<std::string> header = {"policy", "trajectory", "seed"};
  for (const RunColumn& column : RunColumns()) header.push_back(column.name);
  header.push_back("policy_seed");
  systems::CsvWriter csv(header);
  for (const ComparisonResult& result : per_seed) {
    for (std::size_t c = 0; c < result.controllers.size(); ++c) {
      for (std::size_t t = 0; t < result.seeds.size(); ++t) {
        std::vector<systems::CsvCell> row = {result.controllers[c], t, result.seeds[t]};
        for (const RunColumn& column : RunColumns()) row.emplace_back(column.value(result.runs[c][t]));
        row.emplace_back(result.policy_set);
        csv.AddRow(row);
      }
    }
  }
  csv.Write(path);
}

void PlotFigure8(const std::vector<std::string>& controllers, const std::vector<std::vector<double>>& means,
                 const std::vector<std::vector<double>>& errors, const std::string& caption,
                 const std::string& directory) {
  // One data block per metric: controller index, name, mean, error.
  const std::vector<std::pair<std::string, std::string>> panels = {
      {"position RMSE [mm]", "rmse_mm"},
      {"mean kappa", "mean_kappa"},
      {"mean lambda", "mean_lambda"},
      {"mean tension [N]", "mean_tension_n"},
      {"tension rate RMS [N/s]", "tension_rate_rms_n_per_s"},
      {"orientation error RMS [deg]", "phi_rms_deg"},
      {"CPU per control step [us]", "compute_us_per_step"}};
  const std::size_t count = controllers.size();
  std::ostringstream data;
  for (const auto& panel : panels) {
    const std::size_t column = RunColumnIndex(panel.second);
    for (std::size_t c = 0; c < count; ++c) {
      data << c << " " << controllers[c] << " " << means[c][column] << " " << errors[c][column] << "\n";
    }
    data << "\n\n";
  }
  const std::filesystem::path folder = directory;
  const std::string data_path = (folder / "figure8.dat.tmp").string();
  systems::WriteFileAtomically(data_path, data.str(), "PlotFigure8");
  const std::string png = (folder / "figure8.png").string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1900,850 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set multiplot layout 2,4 title " << GnuplotQuote("rcdpr compare: " + caption + " (Fig. 8)") << "\n"
         << "set style fill solid 0.6\nset boxwidth 0.6\nset grid ytics\nunset key\nset xrange [-0.6:" << count - 0.4
         << "]\nset yrange [0:*]\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].second == "compute_us_per_step") script << "set logscale y\nset yrange [*:*]\n";
    script << "set title " << GnuplotQuote(panels[i].first) << "\n"
           << "plot " << GnuplotQuote(data_path) << " index " << i
           << " using 1:3:xtic(2) with boxes lc 'steelblue', '' index " << i
           << " using 1:3:4 with yerrorbars lc 'black' pt 0\n";
  }
  script << "unset multiplot\n";
  RenderWithGnuplotData(script.str(), data_path, png + ".tmp", png);
}

}  // namespace rcdpr::experiments
