#pragma once

#include <string>
#include <utility>
#include <vector>

#include "systems/primitives/vector_log.h"

namespace rcdpr::cdpr {

// What one closed-loop episode achieved, computed from the ClosedLoop log (true pose against the
// reference, over all log samples).
struct EpisodeMetrics {
  double duration_s = 0.0;
  double position_rmse_mm = 0.0;        // of (x, y) against (x_d, y_d)
  double velocity_rmse_mm_per_s = 0.0;  // of (x', y') against (x_d', y_d')
  double max_position_error_mm = 0.0;
  double mean_kappa = 0.0;
  double min_kappa = 0.0;
  double mean_lambda = 0.0;
  double feasible_share = 0.0;            // share of samples with kappa > 0
  double mean_tension_n = 0.0;            // over samples and cables
  double tension_rate_rms_n_per_s = 0.0;  // RMS of the tension change rate: how much tensions fluctuate
  double orientation_rms_deg = 0.0;       // of phi against phi_d (the platform's tilt; phi_d = 0)
  double max_orientation_error_deg = 0.0;
};

// Throws std::invalid_argument when the log is not a ClosedLoop log or has fewer than 2 samples.
EpisodeMetrics CalcEpisodeMetrics(const systems::VectorLog& log);

// One metric of EpisodeMetrics as the tools name and show it: the name that `--expect` bounds and
// CSV columns use, the heading of a comparison table (empty: not a column there) and the member.
struct EpisodeMetricInfo {
  const char* name;
  const char* heading;
  double EpisodeMetrics::*member;
  bool tracking;  // compares against the reference (meaningless when replaying recorded inputs)
};

// Every metric, in a fixed order: the one list that simulate's summary, `--expect`, the comparison
// table and the CSV files derive theirs from.
const std::vector<EpisodeMetricInfo>& EpisodeMetricList();

// The metrics by name (EpisodeMetricList's names and order).
std::vector<std::pair<std::string, double>> NamedMetrics(const EpisodeMetrics& metrics);

}  // namespace rcdpr::cdpr
