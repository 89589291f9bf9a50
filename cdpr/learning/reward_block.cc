#include "cdpr/learning/reward_block.h"

namespace rcdpr::cdpr {

RewardBlock::RewardBlock(RewardKind kind, const RewardWeights& weights, const RewardScales& scales,
                         double tension_min_n)
    : LeafSystem("reward"), kind_(kind), weights_(weights), scales_(scales), tension_min_n_(tension_min_n) {
  for (const char* name : {"desired_pose", "desired_velocity", "pose", "velocity"}) DeclareVectorInputPort(name, 3);
  DeclareVectorInputPort("realized_tensions", 4);
  DeclareVectorInputPort("realized_sliders", 4);
  DeclareVectorInputPort("pose_quality", 2);
  if (kind == RewardKind::kSlider) DeclareVectorInputPort("slider_prior", 4);
  DeclareVectorOutputPort("reward", 1, &RewardBlock::CalcReward, systems::Prerequisites::AllInputs());
}

void RewardBlock::CalcReward(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> reward) const {
  RewardInputs in;
  const Eigen::Vector3d pose_error = get_input_port(0).Eval(context) - get_input_port(2).Eval(context);
  const Eigen::Vector3d velocity_error = get_input_port(1).Eval(context) - get_input_port(3).Eval(context);
  in.position_error_m = pose_error.head<2>();
  in.velocity_error_m_per_s = velocity_error.head<2>();
  in.orientation_error_rad = pose_error[2];
  in.angular_velocity_error_rad_per_s = velocity_error[2];
  in.realized_tensions_n = get_input_port(4).Eval(context);
  in.realized_sliders_m = get_input_port(5).Eval(context);
  const Eigen::VectorXd& quality = get_input_port(6).Eval(context);
  in.kappa = quality[0];
  in.lambda = quality[1];
  in.tension_min_n = tension_min_n_;
  in.slider_prior_m =
      kind_ == RewardKind::kSlider ? Eigen::Vector4d(get_input_port(7).Eval(context)) : Eigen::Vector4d::Zero();
  reward[0] = cdpr::CalcReward(kind_, weights_, scales_, in);
}

}  // namespace rcdpr::cdpr
