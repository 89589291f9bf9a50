#pragma once

#include "cdpr/learning/reward.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// The reward of eqs. (8)-(11) as a block, on the true state at the end of each control step.
// Ports: inputs "desired_pose", "desired_velocity", "pose", "velocity" (3 each),
// "realized_tensions", "realized_sliders" (4 each), "pose_quality" (2: kappa, lambda), and for
// eq. (10) "slider_prior" (4, l_s*); output "reward" (1, direct feedthrough).
class RewardBlock final : public systems::LeafSystem {
 public:
  RewardBlock(RewardKind kind, const RewardWeights& weights, const RewardScales& scales, double tension_min_n);

 private:
  void CalcReward(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> reward) const;

  RewardKind kind_;
  RewardWeights weights_;
  RewardScales scales_;
  double tension_min_n_;
};

}  // namespace rcdpr::cdpr
