#pragma once

#include "cdpr/model/cdpr_model.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// The rCDPR platform dynamics of eq. (2): M x_e'' + D x_e' = P(x_e, l_s') tau', no gravity.
// Ports: inputs "tensions" (4, N, the realised tensions tau'), "sliders" (4, m, the realised
// slider positions l_s'); outputs "pose" (3: x m, y m, phi rad), "velocity" (3), "pose_quality"
// (2: kappa of eq. (4), lambda of eq. (5) at the true pose; direct feedthrough from "sliders").
// State: continuous [x, y, phi, x', y', phi'], by default at rest at the frame centre.
class CdprPlant final : public systems::LeafSystem {
 public:
  explicit CdprPlant(const CdprModel& model);

  const CdprModel& model() const { return model_; }
  void SetPose(systems::Context* context, const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) const;

  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override;

 private:
  void CalcPose(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> pose) const;
  void CalcVelocity(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> velocity) const;
  void CalcPoseQualityOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> quality) const;

  CdprModel model_;
  Eigen::Vector3d inverse_mass_;
  Eigen::Vector3d damping_;
};

}  // namespace rcdpr::cdpr
