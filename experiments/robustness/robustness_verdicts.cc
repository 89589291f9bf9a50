#include "experiments/robustness/robustness_verdicts.h"

#include <limits>

#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {
namespace {

// The set of `controller` that stands for set `set` of another controller.
std::size_t SetFor(const RobustnessResult& result, std::size_t controller, std::size_t set) {
  return result.per_set[controller] ? set : 0;
}

// The best controller of one kind at a level in `column`: the lowest mean among those whose every
// run completed and that `eligible` admits; -1 when there is none.
template <typename Eligible>
int Best(const RobustnessResult& result, std::size_t axis, std::size_t level, const std::string& column,
         Eligible eligible) {
  int best = -1;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < result.controllers.size(); ++c) {
    if (!eligible(c)) continue;
    const LevelSummary summary = SummarizeLevel(result, axis, level, c, column);
    if (summary.AllCompleted() && summary.value.mean < lowest) {
      lowest = summary.value.mean;
      best = static_cast<int>(c);
    }
  }
  return best;
}

// learned - model_based per set (mean over the references), or per reference when there is one set.
void PairedDifference(const RobustnessResult& result, RobustnessVerdict* verdict, std::size_t learned,
                      std::size_t model_based) {
  const std::size_t column = RunColumnIndex(verdict->column);
  const auto& value = RunColumns()[column].value;
  const std::size_t sets = result.SetsOf(learned);
  std::vector<double> per_set, per_reference;
  for (std::size_t s = 0; s < sets; ++s) {
    double sum = 0.0;
    for (std::size_t r = 0; r < result.seeds.size(); ++r) {
      const double d =
          value(result.At(verdict->axis, verdict->level, learned, s, r).run) -
          value(result.At(verdict->axis, verdict->level, model_based, SetFor(result, model_based, s), r).run);
      sum += d;
      per_reference.push_back(d);
    }
    per_set.push_back(sum / static_cast<double>(result.seeds.size()));
  }
  if (sets >= 2) {
    verdict->difference = CalcMeanInterval(per_set);
    verdict->basis = StringPrintf("%d training seeds", verdict->difference.n);
  } else {
    verdict->difference = CalcMeanInterval(per_reference);
    verdict->basis = StringPrintf("1 training seed: %d references", verdict->difference.n);
  }
  // One sample has no interval: it can show neither side.
  const bool interval = verdict->difference.n >= 2;
  verdict->verdict = interval && verdict->difference.high() < 0.0  ? "holds"
                     : interval && verdict->difference.low() > 0.0 ? "reversed"
                                                                   : "not distinguishable";
}

}  // namespace

const std::vector<std::string>& RobustnessColumns() {
  static const std::vector<std::string> columns = {"rmse_mm", "phi_rms_deg"};
  return columns;
}

LevelSummary SummarizeLevel(const RobustnessResult& result, std::size_t axis, std::size_t level, std::size_t controller,
                            const std::string& column) {
  const auto& value = RunColumns()[RunColumnIndex(column)].value;
  LevelSummary summary;
  std::vector<double> set_means;
  for (std::size_t s = 0; s < result.SetsOf(controller); ++s) {
    double sum = 0.0;
    int completed = 0;
    for (std::size_t r = 0; r < result.seeds.size(); ++r) {
      const StudyRun& run = result.At(axis, level, controller, s, r);
      if (run.outcome == RunOutcome::kCompleted) {
        sum += value(run.run);
        ++completed;
      }
      summary.diverged += run.outcome == RunOutcome::kDiverged;
      summary.failed += run.outcome == RunOutcome::kFailed;
    }
    summary.completed += completed;
    if (completed > 0) set_means.push_back(sum / completed);
  }
  summary.value = CalcMeanInterval(set_means);
  return summary;
}

std::vector<double> MeanComputeUs(const RobustnessResult& result) {
  std::vector<double> costs;
  for (std::size_t c = 0; c < result.controllers.size(); ++c) {
    double sum = 0.0;
    long count = 0;
    for (std::size_t a = 0; a < result.study.axes.size(); ++a) {
      for (std::size_t l = 0; l < result.study.axes[a].levels.size(); ++l) {
        for (std::size_t s = 0; s < result.SetsOf(c); ++s) {
          for (std::size_t r = 0; r < result.seeds.size(); ++r) {
            const StudyRun& run = result.At(a, l, c, s, r);
            if (run.outcome == RunOutcome::kFailed) continue;
            sum += run.run.compute_us_per_step;
            ++count;
          }
        }
      }
    }
    costs.push_back(count > 0 ? sum / static_cast<double>(count) : 0.0);
  }
  return costs;
}

std::vector<RobustnessVerdict> EvaluateRobustness(const RobustnessResult& result) {
  const std::vector<double> costs = MeanComputeUs(result);
  std::vector<RobustnessVerdict> verdicts;
  for (std::size_t a = 0; a < result.study.axes.size(); ++a) {
    for (std::size_t l = 0; l < result.study.axes[a].levels.size(); ++l) {
      for (const std::string& column : RobustnessColumns()) {
        RobustnessVerdict verdict;
        verdict.axis = a;
        verdict.level = l;
        verdict.column = column;
        const int learned = Best(result, a, l, column, [&](std::size_t c) { return result.learned[c]; });
        const int model_based = learned < 0 ? -1 : Best(result, a, l, column, [&](std::size_t c) {
          return !result.learned[c] && costs[c] <= kEqualCostFactor * costs[learned];
        });
        if (learned < 0) {
          verdict.verdict = "untestable";
          verdict.reason = "no learned controller completed every run";
        } else if (model_based < 0) {
          verdict.learned = result.controllers[learned];
          verdict.verdict = "untestable";
          verdict.reason = "no model-based controller of equal or lower cost completed every run";
        } else {
          verdict.learned = result.controllers[learned];
          verdict.model_based = result.controllers[model_based];
          PairedDifference(result, &verdict, learned, model_based);
        }
        verdicts.push_back(verdict);
      }
    }
  }
  return verdicts;
}

}  // namespace rcdpr::experiments
