#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rcdpr::experiments {

// One bound of `--expect "rmse_mm<0.5, feasible_share>=1"`.
struct Expectation {
  std::string metric;
  std::string comparison;  // <, <=, >, >=
  double bound = 0.0;
};

struct ExpectationResult {
  Expectation expectation;
  double value = 0.0;
  bool passed = false;
  std::string Describe() const;  // "rmse_mm < 0.5: 0.231 (ok)" or "... (FAILED)"
};

// Parses comma-separated bounds; throws UsageError for a malformed bound or a metric not in
// `metric_names` (listing them).
std::vector<Expectation> ParseExpectations(const std::string& text, const std::vector<std::string>& metric_names);
std::vector<ExpectationResult> CheckExpectations(const std::vector<Expectation>& expectations,
                                                 const std::vector<std::pair<std::string, double>>& metrics);

}  // namespace rcdpr::experiments
