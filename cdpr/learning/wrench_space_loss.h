#pragma once

#include <string>

#include <Eigen/Core>

#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/learning/observation.h"
#include "cdpr/model/cdpr_model.h"
#include "learning/imitation/imitation_loss.h"

namespace rcdpr::cdpr {

// The imitation loss of a tension student in wrench space (docs/imitation.md): a tension error
// d = tau - tau* matters by the pose error it causes, so
//   l(tau) = ||S P(x, l_s) d||^2 + (w_null ||d||)^2,   W = P^T S^2 P + w_null^2 I,
// with P the pulling map at the observation's measured pose and realised sliders, S = diag(1 / (m
// Kp_x), 1 / (m Kp_y), 1 / (I Kp_phi)) the static compliance of the teacher's computed-torque loop
// (m per N, rad per N m: a wrench error dw leaves the pose error S dw), and w_null (m per N) a small
// weight on the part of d in P's null space, which moves the platform not at all but must stay
// bounded. Against a plain mean-squared error, it spends the student's capacity where errors tilt
// the platform (10 mN across the platform is about 1 deg) and lets it err along the null vector.
class WrenchSpaceLoss final : public learning::ImitationLoss {
 public:
  // `scaling` is the students' observation's (to read pose and sliders back); `gains` the teacher's.
  WrenchSpaceLoss(const CdprModel& model, const ObservationScaling& scaling, const ComputedTorqueGains& gains,
                  double null_weight_m_per_n);

  std::string name() const override { return "wrench"; }
  void CalcMetric(const Eigen::Ref<const Eigen::VectorXd>& observation,
                  Eigen::Ref<Eigen::MatrixXd> metric) const override;

  const Eigen::Vector3d& compliance() const { return compliance_; }

 private:
  CdprModel model_;
  ObservationScaling scaling_;
  Eigen::Vector3d compliance_;
  double null_weight_m_per_n_;
};

}  // namespace rcdpr::cdpr
