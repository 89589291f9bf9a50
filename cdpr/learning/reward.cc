#include "cdpr/learning/reward.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rcdpr::cdpr {

double CalcReward(RewardKind kind, const RewardWeights& w, const RewardScales& s, const RewardInputs& in) {
  const PoseErrorScales& pose = s.pose_error;
  const double orientation =
      pose.orientation_error_rad > 0.0 ? in.orientation_error_rad / pose.orientation_error_rad : 0.0;
  const double angular_velocity = pose.angular_velocity_error_rad_per_s > 0.0
                                      ? in.angular_velocity_error_rad_per_s / pose.angular_velocity_error_rad_per_s
                                      : 0.0;
  const double position = std::hypot(in.position_error_m.norm() / s.position_error_m, orientation);
  const double velocity = std::hypot(in.velocity_error_m_per_s.norm() / s.velocity_error_m_per_s, angular_velocity);
  const double tension =
      ((Eigen::Vector4d::Constant(in.tension_min_n) - in.realized_tensions_n) / s.tension_range_n).squaredNorm();
  switch (kind) {
    case RewardKind::kTensionsOnly:
    case RewardKind::kTension: return -w.w1 * position - w.w2 * velocity - w.w3 * tension;
    case RewardKind::kEndToEnd:
      return -w.w1 * position - w.w2 * velocity - w.w3 * tension - w.w4 * (1.0 - in.kappa) - w.w5 * (1.0 - in.lambda);
    case RewardKind::kSlider:
      return -w.w1 * ((in.slider_prior_m - in.realized_sliders_m) / s.slider_travel_m).squaredNorm() -
             w.w2 * (1.0 - in.kappa) - w.w3 * (1.0 - in.lambda);
  }
  throw std::logic_error("CalcReward: unhandled reward kind");
}

RewardScales MakeRewardScales(const CdprParameters& robot, const ObservationScales& observation,
                              const PoseErrorScales& pose_error) {
  RewardScales scales;
  scales.position_error_m = observation.position_error_scale_m;
  scales.velocity_error_m_per_s = observation.velocity_error_scale_m_per_s;
  scales.tension_range_n = robot.tension_max_n - robot.tension_min_n;
  scales.slider_travel_m = std::max(robot.slider_max_m - robot.slider_min_m, 1e-9);
  scales.pose_error = pose_error;
  return scales;
}

}  // namespace rcdpr::cdpr
