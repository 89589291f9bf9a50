#include "cdpr/learning/reward.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::cdpr {

double CalcReward(RewardKind kind, const RewardWeights& w, const RewardScales& s, const RewardInputs& in) {
  const double orientation = s.orientation_error_rad > 0.0 ? in.orientation_error_rad / s.orientation_error_rad : 0.0;
  const double angular_velocity = s.angular_velocity_error_rad_per_s > 0.0
                                      ? in.angular_velocity_error_rad_per_s / s.angular_velocity_error_rad_per_s
                                      : 0.0;
  const double position = std::hypot(in.position_error_m.norm() / s.position_error_m, orientation);
  const double velocity = std::hypot(in.velocity_error_m_per_s.norm() / s.velocity_error_m_per_s, angular_velocity);
  const double tension = ((Eigen::Vector4d::Constant(in.tension_min_n) - in.realized_tensions_n) / s.tension_range_n)
                             .squaredNorm();
  switch (kind) {
    case RewardKind::kTensionsOnly:
    case RewardKind::kTension:
      return -w.w1 * position - w.w2 * velocity - w.w3 * tension;
    case RewardKind::kEndToEnd:
      return -w.w1 * position - w.w2 * velocity - w.w3 * tension - w.w4 * (1.0 - in.kappa) - w.w5 * (1.0 - in.lambda);
    case RewardKind::kSlider:
      return -w.w1 * ((in.slider_prior_m - in.realized_sliders_m) / s.slider_travel_m).squaredNorm() -
             w.w2 * (1.0 - in.kappa) - w.w3 * (1.0 - in.lambda);
  }
  throw std::logic_error("CalcReward: unhandled reward kind");
}

}  // namespace rcdpr::cdpr
