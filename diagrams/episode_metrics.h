#pragma once

#include <string>
#include <utility>
#include <vector>

#include "systems/primitives/vector_log.h"

namespace rcdpr::diagrams {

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
  double feasible_share = 0.0;  // share of samples with kappa > 0
  double mean_tension_n = 0.0;  // over samples and cables
  double tension_rate_rms_n_per_s = 0.0;  // RMS of the tension change rate: how much tensions fluctuate
};

// Throws std::invalid_argument when the log is not a ClosedLoop log or has fewer than 2 samples.
EpisodeMetrics CalcEpisodeMetrics(const systems::VectorLog& log);

// The metrics by name (the names `rcdpr simulate --expect` and the CSV files use), in a fixed order.
std::vector<std::pair<std::string, double>> NamedMetrics(const EpisodeMetrics& metrics);

}  // namespace rcdpr::diagrams
