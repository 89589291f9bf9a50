#pragma once

#include <string>

#include <Eigen/Core>

#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// Eq. (7) has this many entries: x_e (3), x_e' (3), e_x (3), e_x' (3), kappa, lambda, tau' (4), l_s' (4).
constexpr int kObservationSize = 22;

// What a policy observes: eq. (7), the paper's and the default of pi1-pi4, or eq. (7) followed by
// the reference's feed-forward, the desired acceleration x_d'' (3 more entries), which the
// model-based tension law uses and eq. (7) lacks.
enum class ObservationVariant { kEq7, kFeedForward };

// "eq7", "feedforward"; ParseObservationVariant throws std::invalid_argument for another name.
std::string ObservationVariantName(ObservationVariant variant);
ObservationVariant ParseObservationVariant(const std::string& name);
// 22 for eq. (7), 25 with the feed-forward.
int ObservationSizeOf(ObservationVariant variant);

// The fixed affine normalisation of the observation: observation = (raw - offset) ./ scale. Poses
// are centred on the frame and scaled by its half side (phi by `angle_scale_rad`), velocities by
// the reference's peak speed, errors by their own scales, tensions and sliders to [-1, 1] over
// their limits; kappa and lambda are already in [-1, 1]; the desired acceleration by its own
// scales. Policies carry it in their metadata, in single precision, so its values are rounded to
// floats. The default is eq. (7)'s identity.
struct ObservationScaling {
  ObservationVariant variant = ObservationVariant::kEq7;
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(kObservationSize);
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(kObservationSize);
};

// The error, angle and acceleration scales the robot's configuration does not give.
struct ObservationScales {
  double angle_scale_rad = 0.1;
  double angular_velocity_scale_rad_per_s = 1.0;
  double position_error_scale_m = 0.01;
  double velocity_error_scale_m_per_s = 0.05;
  // The feed-forward variant's x_d'' and phi_d'' (the default references peak near 0.5 m/s^2).
  double acceleration_scale_m_per_s2 = 0.5;
  double angular_acceleration_scale_rad_per_s2 = 1.0;
};

ObservationScaling MakeObservationScaling(const CdprParameters& robot, double peak_speed_m_per_s,
                                          const ObservationScales& scales,
                                          ObservationVariant variant = ObservationVariant::kEq7);

// The raw signals the observation is made of, as a controller sees them (measured, not true, pose).
struct ObservationInputs {
  Eigen::Vector3d measured_pose;
  Eigen::Vector3d measured_velocity;
  Eigen::Vector3d desired_pose;
  Eigen::Vector3d desired_velocity;
  Eigen::Vector4d realized_tensions;
  Eigen::Vector4d realized_sliders;
  Eigen::Vector3d desired_acceleration = Eigen::Vector3d::Zero();  // read by the feed-forward variant only
};

// Eq. (7), normalised: [x_e, x_e', e_x = x_d - x_e, e_x' = x_d' - x_e', kappa, lambda, tau', l_s'],
// with kappa and lambda of the measured pose and the realised sliders, then x_d'' for the
// feed-forward variant. `observation` has ObservationSizeOf(scaling.variant) entries. Allocates
// nothing.
void CalcObservation(const CdprModel& model, const ObservationScaling& scaling, const ObservationInputs& inputs,
                     Eigen::Ref<Eigen::VectorXd> observation);

}  // namespace rcdpr::cdpr
