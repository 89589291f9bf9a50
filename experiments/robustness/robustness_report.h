#pragma once

#include <string>
#include <vector>

#include "experiments/robustness/robustness.h"
#include "experiments/robustness/robustness_verdicts.h"

namespace rcdpr::experiments {

// The printed report: per axis and column a table of "mean +- half-width" per controller and level
// with the runs that diverged or failed, then per axis the levels at which learning pays, at which
// it is reversed, and at which the study cannot tell.
std::string FormatRobustnessReport(const RobustnessResult& result, const std::vector<RobustnessVerdict>& verdicts);

// robustness.csv: a row per run: controller, learned (0/1), axis, level, reference (its seed),
// training_seed (the set's label, "none" for a controller without actors), outcome, then the
// columns of RunColumns().
void WriteRobustnessCsv(const RobustnessResult& result, const std::string& path);
// verdicts.csv: axis, level, column, learned, model_based, mean, ci_low, ci_high, n, basis,
// verdict.
void WriteRobustnessVerdictsCsv(const RobustnessResult& result, const std::vector<RobustnessVerdict>& verdicts,
                                const std::string& path);

// robustness_<axis>.png in `directory` (gnuplot): per column of RobustnessColumns() a panel of each
// controller's mean against the level, with its 95% band across the training seeds.
void PlotRobustnessAxis(const RobustnessResult& result, std::size_t axis, const std::string& directory);

}  // namespace rcdpr::experiments
