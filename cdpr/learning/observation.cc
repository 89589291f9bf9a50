#include "cdpr/learning/observation.h"

#include <stdexcept>

namespace rcdpr::cdpr {

std::string ObservationVariantName(ObservationVariant variant) {
  return variant == ObservationVariant::kFeedForward ? "feedforward" : "eq7";
}

ObservationVariant ParseObservationVariant(const std::string& name) {
  if (name == "eq7") return ObservationVariant::kEq7;
  if (name == "feedforward") return ObservationVariant::kFeedForward;
  throw std::invalid_argument("unknown observation '" + name + "' (expected eq7 or feedforward)");
}

int ObservationSizeOf(ObservationVariant variant) {
  return variant == ObservationVariant::kFeedForward ? kObservationSize + 3 : kObservationSize;
}

ObservationScaling MakeObservationScaling(const CdprParameters& robot, double peak_speed_m_per_s,
                                          const ObservationScales& scales, ObservationVariant variant) {
  ObservationScaling s;
  s.variant = variant;
  s.offset = Eigen::VectorXd::Zero(ObservationSizeOf(variant));
  s.scale = Eigen::VectorXd::Ones(ObservationSizeOf(variant));
  const double half_side = 0.5 * robot.frame_side_m;
  s.offset.segment<2>(0).setConstant(half_side);
  s.scale.segment<3>(0) << half_side, half_side, scales.angle_scale_rad;
  s.scale.segment<3>(3) << peak_speed_m_per_s, peak_speed_m_per_s, scales.angular_velocity_scale_rad_per_s;
  s.scale.segment<3>(6) << scales.position_error_scale_m, scales.position_error_scale_m, scales.angle_scale_rad;
  s.scale.segment<3>(9) << scales.velocity_error_scale_m_per_s, scales.velocity_error_scale_m_per_s,
      scales.angular_velocity_scale_rad_per_s;
  s.offset.segment<4>(14).setConstant(0.5 * (robot.tension_min_n + robot.tension_max_n));
  s.scale.segment<4>(14).setConstant(0.5 * (robot.tension_max_n - robot.tension_min_n));
  s.offset.segment<4>(18).setConstant(0.5 * (robot.slider_min_m + robot.slider_max_m));
  // A robot without slider travel (min = max) keeps its sliders at 0 in the observation.
  s.scale.segment<4>(18).setConstant(std::max(0.5 * (robot.slider_max_m - robot.slider_min_m), 1e-9));
  if (variant == ObservationVariant::kFeedForward) {
    s.scale.segment<3>(kObservationSize) << scales.acceleration_scale_m_per_s2, scales.acceleration_scale_m_per_s2,
        scales.angular_acceleration_scale_rad_per_s2;
  }
  // Policy files store the scaling in single precision; rounding here makes the training environment
  // normalise exactly as a deployed policy does.
  s.offset = s.offset.cast<float>().cast<double>();
  s.scale = s.scale.cast<float>().cast<double>();
  return s;
}

void CalcObservation(const CdprModel& model, const ObservationScaling& scaling, const ObservationInputs& inputs,
                     Eigen::Ref<Eigen::VectorXd> observation) {
  const PoseQuality quality = model.CalcPoseQuality(inputs.measured_pose, inputs.realized_sliders);
  observation.segment<3>(0) = inputs.measured_pose;
  observation.segment<3>(3) = inputs.measured_velocity;
  observation.segment<3>(6) = inputs.desired_pose - inputs.measured_pose;
  observation.segment<3>(9) = inputs.desired_velocity - inputs.measured_velocity;
  observation[12] = quality.kappa;
  observation[13] = quality.lambda;
  observation.segment<4>(14) = inputs.realized_tensions;
  observation.segment<4>(18) = inputs.realized_sliders;
  if (scaling.variant == ObservationVariant::kFeedForward) {
    observation.segment<3>(kObservationSize) = inputs.desired_acceleration;
  }
  observation = (observation - scaling.offset).cwiseQuotient(scaling.scale);
}

}  // namespace rcdpr::cdpr
