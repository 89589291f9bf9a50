#pragma once

#include "cdpr/model/cdpr_model.h"
#include "cdpr/model/elastic_cable.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// The rCDPR platform dynamics of eq. (2): M x_e'' + D x_e' = P(x_e, l_s') tau', no gravity, with
// rigid cables that pull with the realised tensions tau' (the default), or with elastic cables
// that pull with tensions of their own (ElasticCables: each an axial spring-damper reeled by a
// winch whose commanded tension is the input), as a true robot unlike its model may have.
// Ports: inputs "tensions" (4, N: the realised tensions tau', or the winches' commands),
// "sliders" (4, m, the realised slider positions l_s'); outputs "pose" (3: x m, y m, phi rad),
// "velocity" (3), "pose_quality" (2: kappa of eq. (4), lambda of eq. (5) at the true pose; direct
// feedthrough from "sliders"), and with elastic cables "cable_tensions" (4, N: what the cables
// pull with; direct feedthrough from "sliders"). State: continuous [x, y, phi, x', y', phi'], by
// default at rest at the frame centre; with elastic cables followed by the rest lengths L0 (4, m)
// and their rates L0' (4, m/s).
class CdprPlant final : public systems::LeafSystem {
 public:
  explicit CdprPlant(const CdprModel& model);
  // Throws std::invalid_argument unless EA > 0, c >= 0, m_w > 0 and b_w >= 0.
  CdprPlant(const CdprModel& model, const ElasticCables& cables);

  const CdprModel& model() const { return model_; }
  bool elastic() const { return elastic_; }
  const ElasticCables& cables() const { return cables_; }

  // Sets the platform's pose and velocity (with elastic cables, the cables as they are).
  void SetPose(systems::Context* context, const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) const;
  // Elastic cables only (std::logic_error otherwise): the rest lengths at which every cable pulls
  // `tension_n` at the platform's pose in `context` with the sliders at `sliders_m`, the winches at
  // rest.
  void SetCablesAtRest(systems::Context* context, const Eigen::Vector4d& sliders_m, double tension_n) const;

  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override;

 private:
  // The cables' tensions and the pulling map at the state of `context` (elastic cables).
  Eigen::Vector4d CalcCableTensions(const systems::Context& context, PullingMap* pulling_map) const;
  void CalcPose(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> pose) const;
  void CalcVelocity(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> velocity) const;
  void CalcPoseQualityOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> quality) const;

  CdprModel model_;
  Eigen::Vector3d inverse_mass_;
  Eigen::Vector3d damping_;
  bool elastic_ = false;
  ElasticCables cables_;
};

}  // namespace rcdpr::cdpr
