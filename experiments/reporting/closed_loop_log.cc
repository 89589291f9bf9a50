#include "experiments/reporting/closed_loop_log.h"

#include <stdexcept>

#include "cdpr/closed_loop/closed_loop.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

// How far a realised slider (m) or tension (N) may lie outside its bounds: the clamp's step
// current + (command - current) may round past the end of the travel by an ulp or so.
constexpr double kBoundSlack = 1e-9;

// The columns of the realised sliders or tensions and their bounds, named with their unit.
struct Bounded {
  const char* prefix;  // the columns prefix1..prefix4
  double min, max;
  const char* unit;
  const char* what;
};

}  // namespace

void WriteClosedLoopLog(const std::string& log_csv, const systems::VectorLog& log) {
  std::vector<std::string> header = {"time"};
  const auto& names = cdpr::ClosedLoop::LogColumnNames();
  header.insert(header.end(), names.begin(), names.end());
  Eigen::MatrixXd rows(log.num_samples(), header.size());
  rows.col(0) = log.sample_times();
  rows.rightCols(names.size()) = log.data().transpose();
  systems::CsvWriter csv(header);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) csv.AddNumericRow(rows.row(r));
  csv.Write(log_csv);
}

systems::VectorLog ReadClosedLoopLog(const std::string& log_csv, const cdpr::CdprConfig& config) {
  const cdpr::CdprParameters& robot = config.robot;
  std::vector<std::string> columns = {"time"};
  const auto& names = cdpr::ClosedLoop::LogColumnNames();
  columns.insert(columns.end(), names.begin(), names.end());
  const systems::CsvTable table = systems::ReadCsv(log_csv, columns);
  const Eigen::Index samples = table.rows.rows();
  const auto at = [&](Eigen::Index row) { return log_csv + ":" + std::to_string(table.line_numbers[row]); };
  const Eigen::VectorXd times = table.rows.col(table.Column("time"));
  for (Eigen::Index k = 1; k < samples; ++k) {
    if (!(times[k] > times[k - 1])) {
      throw std::runtime_error(at(k) + ": time " + systems::FormatShortest(times[k]) + " s does not come after " +
                               systems::FormatShortest(times[k - 1]) + " s of line " +
                               std::to_string(table.line_numbers[k - 1]) + " (times must increase)");
    }
  }
  const Bounded bounded[] = {{"ls", robot.slider_min_m, robot.slider_max_m, " m", "slider travel"},
                             {"tau", robot.tension_min_n, robot.tension_max_n, " N", "tension limits"}};
  for (const Bounded& bound : bounded) {
    for (int i = 1; i <= cdpr::kNumCables; ++i) {
      const std::string name = bound.prefix + std::to_string(i);
      const int column = table.Column(name);
      for (Eigen::Index k = 0; k < samples; ++k) {
        const double value = table.rows(k, column);
        if (value >= bound.min - kBoundSlack && value <= bound.max + kBoundSlack) continue;
        throw std::runtime_error(at(k) + ": column '" + name + "': " + systems::FormatShortest(value) + bound.unit +
                                 " is outside the " + bound.what + " [" + systems::FormatShortest(bound.min) + ", " +
                                 systems::FormatShortest(bound.max) + "]" + bound.unit + " of " + config.source +
                                 " (was the run made with another configuration?)");
      }
    }
  }
  std::vector<int> signal_columns;
  for (const std::string& name : names) signal_columns.push_back(table.Column(name));
  systems::VectorLog log(static_cast<int>(names.size()), static_cast<int>(samples));
  Eigen::VectorXd value(names.size());
  for (Eigen::Index k = 0; k < samples; ++k) {
    for (std::size_t c = 0; c < names.size(); ++c) value[c] = table.rows(k, signal_columns[c]);
    log.AddSample(times[k], value);
  }
  return log;
}

}  // namespace rcdpr::experiments
