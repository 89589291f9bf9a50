#pragma once

#include <string>
#include <vector>

#include "experiments/comparison/comparison.h"
#include "experiments/reporting/statistics.h"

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

// Over several training seeds (one ComparisonResult per set of trained actors, the same
// controllers and references): per controller and column, the mean over the seeds of the per-seed
// mean over the references, with its 95% t interval across the seeds. [controller][column]
using SeededStatistics = std::vector<std::vector<MeanInterval>>;
SeededStatistics CalcSeededStatistics(const std::vector<ComparisonResult>& per_seed);

// The table of several seeds: "mean +- 95% half-width" across the seeds, and the compute-time
// ratios to `baseline`.
std::string FormatSeededComparisonTable(const std::vector<ComparisonResult>& per_seed,
                                        const SeededStatistics& statistics, const std::string& baseline);

// summary.csv: one row per set of trained actors, controller and reference, columns policy,
// trajectory (0-based index), seed (the reference's), the names of RunColumns(), and policy_seed
// (the set's label).
void WriteComparisonCsv(const std::vector<ComparisonResult>& per_seed, const std::string& path);

// figure8.png in `directory` (gnuplot): one panel per metric of Fig. 8 (position RMSE, kappa,
// lambda, tension, tension rate, compute time) and the orientation error (the platform's tilt,
// which the paper's figure does not show), a bar per controller of `means` with error bars
// `errors` ([controller][column of RunColumns()]), described by `caption` ("mean and SD over the
// references", ...).
void PlotFigure8(const std::vector<std::string>& controllers, const std::vector<std::vector<double>>& means,
                 const std::vector<std::vector<double>>& errors, const std::string& caption,
                 const std::string& directory);

}  // namespace rcdpr::experiments
