#include "cdpr/controllers/lqr_tracking_controller.h"

#include <stdexcept>
#include <string>
#include <utility>

#include <unsupported/Eigen/MatrixFunctions>

#include "systems/analysis/linear_quadratic_regulator.h"

namespace rcdpr::cdpr {
namespace {

// Zero-order-hold discretisation over period T: exp([[A, B], [0, 0]] T) = [[A_d, B_d], [0, I]].
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> DiscretiseWithHold(const systems::LinearSystemMatrices& linear,
                                                               double period_s) {
  const Eigen::Index n = linear.A.rows();
  const Eigen::Index m = linear.B.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = linear.A * period_s;
  augmented.topRightCorner(n, m) = linear.B * period_s;
  const Eigen::MatrixXd transition = augmented.exp();
  return {transition.topLeftCorner(n, n), transition.topRightCorner(n, m)};
}

Eigen::Matrix<double, 3, 6> DesignGain(const CdprModel& model, const LqrTrackingWeights& weights,
                                       double control_period_s) {
  Eigen::Vector3d wrench_scale = weights.wrench_scale;
  if (wrench_scale.isZero()) wrench_scale = LqrTrackingController::BrysonWrenchScale(model);
  Eigen::Matrix<double, 6, 1> state_scale;
  state_scale << weights.pose_error_scale, weights.velocity_error_scale;
  if (!(state_scale.minCoeff() > 0.0) || !(wrench_scale.minCoeff() > 0.0) || !(control_period_s > 0.0)) {
    throw std::invalid_argument(
        "LqrTrackingController: the error and wrench scales and the control period must be "
        "positive, got a smallest error scale of " +
        std::to_string(state_scale.minCoeff()) + ", wrench scale " + std::to_string(wrench_scale.minCoeff()) +
        " and period " + std::to_string(control_period_s) + " s");
  }
  const Eigen::MatrixXd Q = state_scale.cwiseInverse().cwiseAbs2().asDiagonal();
  const Eigen::MatrixXd R = wrench_scale.cwiseInverse().cwiseAbs2().asDiagonal();
  const auto [A_d, B_d] = DiscretiseWithHold(PlatformWrenchDynamics(model), control_period_s);
  return systems::DiscreteLqr(A_d, B_d, Q, R).K;
}

}  // namespace

systems::LinearSystemMatrices PlatformWrenchDynamics(const CdprModel& model) {
  const Eigen::Matrix3d inverse_mass = model.mass_matrix().inverse();
  systems::LinearSystemMatrices linear;
  linear.A = Eigen::MatrixXd::Zero(6, 6);
  linear.A.topRightCorner<3, 3>().setIdentity();
  linear.A.bottomRightCorner<3, 3>() = -inverse_mass * model.damping_matrix();
  linear.B = Eigen::MatrixXd::Zero(6, 3);
  linear.B.bottomRows<3>() = inverse_mass;
  linear.C = Eigen::MatrixXd::Identity(6, 6);
  linear.D = Eigen::MatrixXd::Zero(6, 3);
  return linear;
}

Eigen::Vector3d LqrTrackingController::BrysonWrenchScale(const CdprModel& model) {
  const double force_n = model.parameters().tension_max_n - model.parameters().tension_min_n;
  return {force_n, force_n, force_n * 0.5 * model.parameters().platform_width_m};
}

LqrTrackingController::LqrTrackingController(const CdprModel& model, const LqrTrackingWeights& weights,
                                             double control_period_s)
    : WrenchTensionController("lqr_tracking", model, control_period_s),
      gain_(DesignGain(model, weights, control_period_s)) {}

Eigen::Vector3d LqrTrackingController::CalcWrench(const TrackingSample& sample) const {
  Eigen::Matrix<double, 6, 1> error;
  error << sample.pose - sample.desired_pose, sample.velocity - sample.desired_velocity;
  return model().mass_matrix() * sample.desired_acceleration + model().damping_matrix() * sample.desired_velocity -
         gain_ * error;
}

}  // namespace rcdpr::cdpr
