#pragma once

#include <string>
#include <vector>

#include "experiments/comparison.h"

namespace rcdpr::experiments {

// Mean and sample standard deviation over the references of one column of RunColumns().
struct ColumnStatistics {
  double mean = 0.0;
  double sd = 0.0;
};
// [controller][column of RunColumns()]
using ComparisonStatistics = std::vector<std::vector<ColumnStatistics>>;

ComparisonStatistics CalcComparisonStatistics(const ComparisonResult& result);

// The comparison table as `rcdpr compare` prints it: a line with the references, workers and wall
// time; a heading per column of RunColumns(); per controller "mean +- SD" of each column and its
// description; then, when `baseline` is among the controllers, the ratio of its compute time per
// control step to each other controller's.
std::string FormatComparisonTable(const ComparisonResult& result, const ComparisonStatistics& statistics,
                                  const std::string& baseline);

// summary.csv: one row per controller and reference, columns policy, trajectory (0-based index),
// seed, then the names of RunColumns().
void WriteComparisonCsv(const ComparisonResult& result, const std::string& path);

// figure8.png in `directory` (gnuplot): bars of the mean with the SD per controller, one panel per
// metric of Fig. 8 (position RMSE, kappa, lambda, tension, tension rate, compute time) and the
// orientation error (the platform's tilt, which the paper's figure does not show).
void PlotFigure8(const ComparisonResult& result, const ComparisonStatistics& statistics, const std::string& directory);

}  // namespace rcdpr::experiments
