#include "experiments/training/sweep_eta.h"

#include <algorithm>

#include "experiments/reporting/statistics.h"
#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {

std::string DescribeSweepEta(const std::vector<std::string>& remaining,
                             const std::map<std::string, std::vector<double>>& durations, int parallel,
                             const std::string& of) {
  if (durations.empty()) return std::string();
  double seconds = 0.0;
  std::vector<std::string> unknown;
  for (const std::string& training : remaining) {
    const auto found = durations.find(training);
    if (found != durations.end() && !found->second.empty()) {
      seconds += CalcMeanInterval(found->second).mean;
    } else if (std::find(unknown.begin(), unknown.end(), training) == unknown.end()) {
      unknown.push_back(training);
    }
  }
  if (seconds == 0.0 && !unknown.empty()) {
    return ", ETA of " + of + " unknown (no " + Join(unknown, ", ") + " job has ended yet)";
  }
  std::string text = StringPrintf(", ETA of %s %.0f s", of.c_str(), seconds / std::max(parallel, 1));
  if (!unknown.empty()) text += " + the " + Join(unknown, ", ") + " jobs (none ended yet)";
  return text;
}

}  // namespace rcdpr::experiments
