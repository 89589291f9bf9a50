#pragma once

#include <string>

#include <Eigen/Core>

#include "cdpr/learning/observation.h"
#include "cdpr/model/cdpr_parameters.h"

namespace rcdpr::cdpr {

// Which reward of Section V-VI an agent learns from.
enum class RewardKind {
  kTensionsOnly,  // eq. (9): A_tau
  kEndToEnd,      // eq. (8): A_{ls,tau}
  kSlider,        // eq. (10): dA_ls
  kTension,       // eq. (11): dA_tau
};

// The weights w_1..w_5 of eqs. (8)-(11), in the order the equations use them, and the scales that
// make the terms dimensionless: errors are divided by the observation's error scales, tensions by
// the tension range, slider errors by the slider travel.
struct RewardWeights {
  double w1 = 1.0;
  double w2 = 0.1;
  double w3 = 0.1;
  double w4 = 0.1;
  double w5 = 0.1;
};

// How e_x and e_x' of eqs. (8), (9) and (11) read the pose x_e = [x, y, phi] of eq. (2): with
// scales > 0 the whole pose error, |e_x| = |((x_d, y_d) - (x, y)) / s_p, (phi_d - phi) / s_phi|
// (and e_x' likewise with the angular velocity), so that the platform's orientation is part of the
// task; with 0 (the default, the first stage's reading) x and y alone, and the agents are free to
// turn the platform.
struct PoseErrorScales {
  double orientation_error_rad = 0.0;
  double angular_velocity_error_rad_per_s = 0.0;
};

struct RewardScales {
  double position_error_m = 0.01;
  double velocity_error_m_per_s = 0.05;
  double tension_range_n = 1.5;
  double slider_travel_m = 0.57;
  PoseErrorScales pose_error;  // the orientation's part of e_x and e_x'
};

// What the rewards are computed from, at the end of a control step (true state).
struct RewardInputs {
  Eigen::Vector2d position_error_m;  // (x_d, y_d) - (x, y)
  Eigen::Vector2d velocity_error_m_per_s;
  double orientation_error_rad = 0.0;  // phi_d - phi
  double angular_velocity_error_rad_per_s = 0.0;
  Eigen::Vector4d realized_tensions_n;
  Eigen::Vector4d realized_sliders_m;
  Eigen::Vector4d slider_prior_m;  // l_s*, eq. (10) only
  double tension_min_n = 0.0;
  double kappa = 0.0;
  double lambda = 0.0;
};

// eq. (8):  -w1 |e_x| - w2 |e_x'| - w3 |tau_min - tau'|^2 - w4 (1 - kappa) - w5 (1 - lambda)
// eq. (9):  -w1 |e_x| - w2 |e_x'| - w3 |tau_min - tau'|^2
// eq. (10): -w1 |l_s* - l_s'|^2 - w2 (1 - kappa) - w3 (1 - lambda)
// eq. (11): -w1 |e_x| - w2 |e_x'| - w3 |tau_min - tau'|^2
// (eqs. (9) and (11) coincide; their agents differ in what moves the sliders), with the scalings
// above; |e_x| and |e_x'| include the orientation when its scales are > 0 (PoseErrorScales).
double CalcReward(RewardKind kind, const RewardWeights& weights, const RewardScales& scales, const RewardInputs& in);

// The scales of a robot's rewards: the observation's error scales, the robot's tension range and
// slider travel, and the pose term's.
RewardScales MakeRewardScales(const CdprParameters& robot, const ObservationScales& observation,
                              const PoseErrorScales& pose_error);

}  // namespace rcdpr::cdpr
