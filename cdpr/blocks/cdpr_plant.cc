#include "cdpr/blocks/cdpr_plant.h"

namespace rcdpr::cdpr {

CdprPlant::CdprPlant(const CdprModel& model)
    : systems::LeafSystem("plant"),
      model_(model),
      inverse_mass_(model.mass_matrix().diagonal().cwiseInverse()),
      damping_(model.damping_matrix().diagonal()) {
  DeclareVectorInputPort("tensions", kNumCables);
  DeclareVectorInputPort("sliders", kNumCables);
  const double centre_m = 0.5 * model.parameters().frame_side_m;
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(6);
  initial.head<2>().setConstant(centre_m);
  DeclareContinuousState(initial);
  DeclareVectorOutputPort("pose", 3, &CdprPlant::CalcPose, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("velocity", 3, &CdprPlant::CalcVelocity, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("pose_quality", 2, &CdprPlant::CalcPoseQualityOutput,
                          systems::Prerequisites::ContinuousState() | systems::Prerequisites::Input(1));
}

void CdprPlant::SetPose(systems::Context* context, const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) const {
  ValidateContext(*context, "CdprPlant::SetPose");
  auto state = context->get_mutable_continuous_state();
  state.head<3>() = pose;
  state.tail<3>() = velocity;
}

void CdprPlant::DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const {
  const auto state = context.get_continuous_state();
  const Eigen::Vector3d pose = state.head<3>();
  const Eigen::Vector3d velocity = state.tail<3>();
  const Eigen::Vector4d tensions = get_input_port(0).Eval(context);
  const Eigen::Vector4d sliders = get_input_port(1).Eval(context);
  const Eigen::Vector3d wrench = model_.CalcPullingMap(pose, sliders) * tensions;
  derivatives.head<3>() = velocity;
  derivatives.tail<3>() = inverse_mass_.cwiseProduct(wrench - damping_.cwiseProduct(velocity));
}

void CdprPlant::CalcPose(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> pose) const {
  pose = context.get_continuous_state().head<3>();
}

void CdprPlant::CalcVelocity(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> velocity) const {
  velocity = context.get_continuous_state().tail<3>();
}

void CdprPlant::CalcPoseQualityOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> quality) const {
  const PoseQuality q =
      model_.CalcPoseQuality(context.get_continuous_state().head<3>(), get_input_port(1).Eval(context));
  quality << q.kappa, q.lambda;
}

}  // namespace rcdpr::cdpr
