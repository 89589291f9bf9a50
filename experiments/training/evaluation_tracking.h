#pragma once

#include <utility>

#include "cdpr/learning/cdpr_environment.h"

namespace rcdpr::experiments {

// The held-out tracking of one evaluation: what the evaluation environment's lifetime statistics
// gained since the previous one.
class EvaluationTracking {
 public:
  explicit EvaluationTracking(const cdpr::EpisodeTracking& tracking) : tracking_(tracking), before_(tracking) {}

  // RMSE (mm) and phi RMS (deg) over the steps since the last call.
  std::pair<double, double> TakeRmseMmAndPhiRmsDeg();

 private:
  const cdpr::EpisodeTracking& tracking_;
  cdpr::EpisodeTracking before_;
};

}  // namespace rcdpr::experiments
