#include "experiments/comparison_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "experiments/gnuplot.h"
#include "experiments/text_format.h"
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

std::string FormatComparisonTable(const ComparisonResult& result, const ComparisonStatistics& statistics,
                                  const std::string& baseline) {
  int width = 6;
  for (const std::string& name : result.controllers) width = std::max(width, static_cast<int>(name.size()));
  std::string text =
      StringPrintf("%zu references (seeds %llu..%llu), %d worker processes, %.1f s\n", result.seeds.size(),
                   static_cast<unsigned long long>(result.seeds.front()),
                   static_cast<unsigned long long>(result.seeds.back()), result.workers, result.wall_time_s);
  text += StringPrintf("%-*s", width, "policy");
  for (const RunColumn& column : RunColumns()) text += StringPrintf(" %19s", column.heading.c_str());
  text += "\n";
  for (std::size_t c = 0; c < result.controllers.size(); ++c) {
    text += StringPrintf("%-*s", width, result.controllers[c].c_str());
    for (const ColumnStatistics& s : statistics[c]) text += StringPrintf(" %9.4g +- %-7.3g", s.mean, s.sd);
    text += "  " + result.descriptions[c] + "\n";
  }
  const std::size_t compute = RunColumnIndex("compute_us_per_step");
  const auto found = std::find(result.controllers.begin(), result.controllers.end(), baseline);
  if (found != result.controllers.end()) {
    const double reference = statistics[found - result.controllers.begin()][compute].mean;
    for (std::size_t c = 0; c < result.controllers.size(); ++c) {
      const double mean = statistics[c][compute].mean;
      if (result.controllers[c] == baseline || mean <= 0.0) continue;
      const char* name = result.controllers[c].c_str();
      text += StringPrintf("compute time per control step: %s %.3g us, %s %.3g us: %s / %s = %.0f\n", name, mean,
                           baseline.c_str(), reference, baseline.c_str(), name, reference / mean);
    }
  }
  return text;
}

void WriteComparisonCsv(const ComparisonResult& result, const std::string& path) {
  std::vector<std::string> header = {"policy", "trajectory", "seed"};
  for (const RunColumn& column : RunColumns()) header.push_back(column.name);
  systems::CsvWriter csv(header);
  for (std::size_t c = 0; c < result.controllers.size(); ++c) {
    for (std::size_t t = 0; t < result.seeds.size(); ++t) {
      std::vector<systems::CsvCell> row = {result.controllers[c], t, result.seeds[t]};
      for (const RunColumn& column : RunColumns()) row.emplace_back(column.value(result.runs[c][t]));
      csv.AddRow(row);
    }
  }
  csv.Write(path);
}

void PlotFigure8(const ComparisonResult& result, const ComparisonStatistics& statistics, const std::string& directory) {
  // One data block per metric: controller index, name, mean, SD.
  const std::vector<std::pair<std::string, std::string>> panels = {
      {"position RMSE [mm]", "rmse_mm"},
      {"mean kappa", "mean_kappa"},
      {"mean lambda", "mean_lambda"},
      {"mean tension [N]", "mean_tension_n"},
      {"tension rate RMS [N/s]", "tension_rate_rms_n_per_s"},
      {"orientation error RMS [deg]", "phi_rms_deg"},
      {"CPU per control step [us]", "compute_us_per_step"}};
  const std::size_t count = result.controllers.size();
  std::ostringstream data;
  for (const auto& panel : panels) {
    const std::size_t column = RunColumnIndex(panel.second);
    for (std::size_t c = 0; c < count; ++c) {
      data << c << " " << result.controllers[c] << " " << statistics[c][column].mean << " " << statistics[c][column].sd
           << "\n";
    }
    data << "\n\n";
  }
  const std::filesystem::path folder = directory;
  const std::string data_path = (folder / "figure8.dat.tmp").string();
  systems::WriteFileAtomically(data_path, data.str(), "PlotFigure8");
  const std::string png = (folder / "figure8.png").string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1900,850 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set multiplot layout 2,4 title 'rcdpr compare: mean and SD over the references (Fig. 8)'\n"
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
  try {
    RenderWithGnuplot(script.str(), png + ".tmp", png);
  } catch (...) {
    std::filesystem::remove(data_path);
    throw;
  }
  std::filesystem::remove(data_path);
}

}  // namespace rcdpr::experiments
