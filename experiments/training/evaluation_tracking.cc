#include "experiments/training/evaluation_tracking.h"

#include <cmath>

#include "systems/math/constants.h"

namespace rcdpr::experiments {

std::pair<double, double> EvaluationTracking::TakeRmseMmAndPhiRmsDeg() {
  const double steps = static_cast<double>(tracking_.lifetime_steps - before_.lifetime_steps);
  const double squared_m2 = (tracking_.lifetime_squared_error_sum_m2 - before_.lifetime_squared_error_sum_m2).value();
  const double squared_rad2 =
      (tracking_.lifetime_squared_orientation_error_sum_rad2 - before_.lifetime_squared_orientation_error_sum_rad2)
          .value();
  before_ = tracking_;
  return {steps > 0 ? 1e3 * std::sqrt(squared_m2 / steps) : 0.0,
          steps > 0 ? 180.0 / systems::kPi * std::sqrt(squared_rad2 / steps) : 0.0};
}

}  // namespace rcdpr::experiments
