#pragma once

#include <Eigen/Core>

#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// Eq. (7) has this many entries: x_e (3), x_e' (3), e_x (3), e_x' (3), kappa, lambda, tau' (4), l_s' (4).
constexpr int kObservationSize = 22;

// The fixed affine normalisation of the eq. (7) state: observation = (raw - offset) ./ scale. Poses
// are centred on the frame and scaled by its half side (phi by `angle_scale_rad`), velocities by
// the reference's peak speed, errors by their own scales, tensions and sliders to [-1, 1] over
// their limits; kappa and lambda are already in [-1, 1]. Policies carry it in their metadata, in
// single precision, so its values are rounded to floats.
struct ObservationScaling {
  Eigen::Matrix<double, kObservationSize, 1> offset = Eigen::Matrix<double, kObservationSize, 1>::Zero();
  Eigen::Matrix<double, kObservationSize, 1> scale = Eigen::Matrix<double, kObservationSize, 1>::Ones();
};

// The error and angle scales the robot's configuration does not give.
struct ObservationScales {
  double angle_scale_rad = 0.1;
  double angular_velocity_scale_rad_per_s = 1.0;
  double position_error_scale_m = 0.01;
  double velocity_error_scale_m_per_s = 0.05;
};

ObservationScaling MakeObservationScaling(const CdprParameters& robot, double peak_speed_m_per_s,
                                          const ObservationScales& scales);

// The raw signals eq. (7) is made of, as a controller sees them (measured, not true, pose).
struct ObservationInputs {
  Eigen::Vector3d measured_pose;
  Eigen::Vector3d measured_velocity;
  Eigen::Vector3d desired_pose;
  Eigen::Vector3d desired_velocity;
  Eigen::Vector4d realized_tensions;
  Eigen::Vector4d realized_sliders;
};

// Eq. (7), normalised: [x_e, x_e', e_x = x_d - x_e, e_x' = x_d' - x_e', kappa, lambda, tau', l_s'],
// with kappa and lambda of the measured pose and the realised sliders. Allocates nothing.
void CalcObservation(const CdprModel& model, const ObservationScaling& scaling, const ObservationInputs& inputs,
                     Eigen::Ref<Eigen::VectorXd> observation);

}  // namespace rcdpr::cdpr
