#pragma once

#include <Eigen/Core>

#include "cdpr/controllers/wrench_tension_controller.h"
#include "cdpr/model/cdpr_model.h"
#include "systems/analysis/linearize.h"

namespace rcdpr::cdpr {

// The weights of the tracking LQR by Bryson's rule: Q = diag(1 / e_max^2) over the error state
// [x, y, phi, x', y', phi'] - [desired], R = diag(1 / w_max^2) over the wrench [f_x, f_y, m_phi].
// The defaults allow 10 mm and 10 mrad of pose error, 0.1 m/s and 0.1 rad/s of velocity error;
// the wrench scale is derived from the robot (LqrTrackingController::BrysonWrenchScale) unless
// given (all entries > 0).
struct LqrTrackingWeights {
  Eigen::Vector3d pose_error_scale = Eigen::Vector3d(0.01, 0.01, 0.01);
  Eigen::Vector3d velocity_error_scale = Eigen::Vector3d(0.1, 0.1, 0.1);
  Eigen::Vector3d wrench_scale = Eigen::Vector3d::Zero();  // zero: BrysonWrenchScale(model)
};

// The platform dynamics of eq. (2) in wrench coordinates, M x'' + D x' = w: with state
// [pose, velocity] and input w, A = [[0, I], [0, -M^-1 D]] and B = [0; M^-1] (exactly linear: the
// pose enters only through the pulling map, which the tension distribution inverts).
systems::LinearSystemMatrices PlatformWrenchDynamics(const CdprModel& model);

// A tracking LQR for the rCDPR (a tension block, the alternative to ComputedTorqueController).
// Every control period T it measures the error e = [pose - pose_d, velocity - velocity_d] and
// commands the wrench
//   w = M x_d'' + D x_d' - K e,
// whose feed-forward makes the error obey M e'' + D e' = -K e; K is the discrete LQR gain
// (DiscreteLqr) of PlatformWrenchDynamics discretised with a zero-order hold over T (the wrench is
// held between samples), with the weights of LqrTrackingWeights. The tensions follow from the
// TensionDistribution on P(x, l_s'), as for computed torque (ports and state:
// WrenchTensionController).
class LqrTrackingController final : public WrenchTensionController {
 public:
  LqrTrackingController(const CdprModel& model, const LqrTrackingWeights& weights, double control_period_s);

  // Bryson's wrench scale: the tension range tau_max - tau_min as force in x and y, and that force
  // on a lever of half the platform width as moment.
  static Eigen::Vector3d BrysonWrenchScale(const CdprModel& model);

  // The gain K (3 x 6) on [pose error, velocity error].
  const Eigen::Matrix<double, 3, 6>& gain() const { return gain_; }

 private:
  Eigen::Vector3d CalcWrench(const TrackingSample& sample) const override;

  Eigen::Matrix<double, 3, 6> gain_;
};

}  // namespace rcdpr::cdpr
