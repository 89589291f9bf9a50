#pragma once

#include <string>
#include <vector>

#include "experiments/reporting/statistics.h"
#include "experiments/robustness/robustness.h"

namespace rcdpr::experiments {

// The study's two tracking columns of RunColumns(): what its tables, figures and verdicts show.
const std::vector<std::string>& RobustnessColumns();  // rmse_mm, phi_rms_deg

// One controller at one level in one column: per set of trained actors the mean over the completed
// runs, then their mean with a 95% t interval across the sets (a controller without actors has one
// set: its interval is 0), and how its runs ended.
struct LevelSummary {
  MeanInterval value;
  int completed = 0;
  int diverged = 0;
  int failed = 0;
  bool AllCompleted() const { return diverged == 0 && failed == 0; }
};
LevelSummary SummarizeLevel(const RobustnessResult& result, std::size_t axis, std::size_t level, std::size_t controller,
                            const std::string& column);

// Each controller's mean CPU time per control step over all its completed runs of the study (0 when
// none completed): the cost the verdicts compare.
std::vector<double> MeanComputeUs(const RobustnessResult& result);

// Costs within this factor count as equal: a learned policy is matched against model-based
// controllers whose cost is at most kEqualCostFactor times its own (CPU time is measured, and noisy).
inline constexpr double kEqualCostFactor = 1.1;

// Whether learning pays at one level in one column: the best learned controller (the lowest mean
// among those whose every run completed) against the best model-based one (likewise, among those
// of equal or lower cost), on the difference learned - model-based. With several sets of trained
// actors the statistic is, per set, the mean difference over the references and the interval a 95%
// t interval across the sets; with one set, across the references. "holds" (learning pays: the
// interval is below 0), "reversed" (above 0), "not distinguishable", or "untestable" when either
// side has no controller (`reason` says why).
struct RobustnessVerdict {
  std::size_t axis = 0, level = 0;
  std::string column;
  std::string learned, model_based;
  MeanInterval difference;
  std::string basis;
  std::string verdict;
  std::string reason;
};
std::vector<RobustnessVerdict> EvaluateRobustness(const RobustnessResult& result);

}  // namespace rcdpr::experiments
