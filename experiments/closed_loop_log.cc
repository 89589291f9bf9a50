#include "experiments/closed_loop_log.h"

#include "diagrams/closed_loop.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {

void WriteClosedLoopLog(const std::string& log_csv, const systems::VectorLog& log) {
  std::vector<std::string> header = {"time"};
  const auto& names = diagrams::ClosedLoop::LogColumnNames();
  header.insert(header.end(), names.begin(), names.end());
  Eigen::MatrixXd rows(log.num_samples(), header.size());
  rows.col(0) = log.sample_times();
  rows.rightCols(names.size()) = log.data().transpose();
  systems::CsvWriter csv(header);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) csv.AddNumericRow(rows.row(r));
  csv.Write(log_csv);
}

}  // namespace rcdpr::experiments
