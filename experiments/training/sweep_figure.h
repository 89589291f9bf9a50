#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// One training of a sweep over its seeds: the held-out evaluations (evaluations.csv) of each
// seed's run, position RMSE and phi RMS against environment steps, one line per seed, in
// `png` (by gnuplot; the caller checks GnuplotAvailable). `runs` are the run folders, `labels`
// their legends ("seed-0", ...). Throws std::runtime_error when a run has no evaluations.csv.
void PlotSweepEvaluations(const std::string& png, const std::string& title, const std::vector<std::string>& runs,
                          const std::vector<std::string>& labels);

}  // namespace rcdpr::experiments
