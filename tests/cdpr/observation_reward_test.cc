#include <gtest/gtest.h>

#include "cdpr/learning/observation.h"
#include "cdpr/learning/reward.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

TEST(Observation, FollowsEquationSevenAndItsScaling) {
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  ObservationScales scales;
  const ObservationScaling scaling = MakeObservationScaling(config.robot, 0.1, scales);
  ObservationInputs in;
  in.measured_pose << 0.53, 0.33, 0.02;
  in.measured_velocity << 0.05, -0.02, 0.5;
  in.desired_pose << 0.535, 0.32, 0.0;
  in.desired_velocity << 0.06, -0.01, 0.0;
  in.realized_tensions << 0.5, 1.25, 2.0, 0.875;
  in.realized_sliders << 0.0, 0.285, 0.57, 0.1425;
  Eigen::VectorXd o(kObservationSize);
  CalcObservation(model, scaling, in, o);
  const PoseQuality q = model.CalcPoseQuality(in.measured_pose, in.realized_sliders);
  Eigen::VectorXd expected(kObservationSize);
  expected << (0.53 - 0.43) / 0.43, (0.33 - 0.43) / 0.43, 0.02 / 0.1,      // pose
      0.05 / 0.1, -0.02 / 0.1, 0.5 / 1.0,                                  // velocity
      0.005 / 0.01, -0.01 / 0.01, -0.02 / 0.1,                             // e_x = x_d - x_e
      0.01 / 0.05, 0.01 / 0.05, -0.5 / 1.0,                                // its rate
      q.kappa, q.lambda,                                                   // at the measured pose
      -1.0, 0.0, 1.0, -0.5,                                                // tensions over [0.5, 2] N
      -1.0, 0.0, 1.0, -0.5;                                                // sliders over [0, 0.57] m
  EXPECT_LT((o - expected).cwiseAbs().maxCoeff(), 1e-6) << o.transpose();  // the scaling is float-rounded
}

TEST(Reward, EquationsEightToElevenByHand) {
  RewardWeights w{1.0, 0.5, 0.25, 0.2, 0.1};
  RewardScales s;  // 10 mm, 50 mm/s, 1.5 N, 0.57 m
  RewardInputs in;
  in.position_error_m << 0.003, 0.004;           // 5 mm: 0.5 scaled
  in.velocity_error_m_per_s << 0.0, 0.025;       // 0.5 scaled
  in.realized_tensions_n << 0.5, 0.5, 2.0, 0.5;  // (1.5 / 1.5)^2 = 1
  in.tension_min_n = 0.5;
  in.kappa = 0.6;
  in.lambda = 0.8;
  in.realized_sliders_m << 0.0, 0.0, 0.0, 0.0;
  in.slider_prior_m << 0.57, 0.0, 0.0, 0.0;  // (0.57 / 0.57)^2 = 1
  const double tracking = -1.0 * 0.5 - 0.5 * 0.5 - 0.25 * 1.0;
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kTensionsOnly, w, s, in), tracking);
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kTension, w, s, in), tracking);
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kEndToEnd, w, s, in), tracking - 0.2 * 0.4 - 0.1 * 0.2);
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kSlider, w, s, in), -1.0 * 1.0 - 0.5 * 0.4 - 0.25 * 0.2);
  // Without orientation scales the orientation errors do not count (x and y only).
  in.orientation_error_rad = 0.024;
  in.angular_velocity_error_rad_per_s = -0.12;
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kTension, w, s, in), tracking);
}

// With the orientation in e_x: |e_x| = |(5 mm / 10 mm, 0.024 rad / 0.02 rad)| = |(0.5, 1.2)| = 1.3 and
// |e_x'| = |(25 mm/s / 50 mm/s, -0.12 rad/s / 0.1 rad/s)| = |(0.5, -1.2)| = 1.3.
TEST(Reward, ThePoseErrorIncludesTheOrientationWhenScaled) {
  RewardWeights w{1.0, 0.5, 0.25, 0.0, 0.0};
  RewardScales s;
  s.pose_error.orientation_error_rad = 0.02;
  s.pose_error.angular_velocity_error_rad_per_s = 0.1;
  RewardInputs in;
  in.position_error_m << 0.003, 0.004;
  in.velocity_error_m_per_s << 0.025, 0.0;
  in.orientation_error_rad = 0.024;
  in.angular_velocity_error_rad_per_s = -0.12;
  in.realized_tensions_n << 0.5, 0.5, 0.5, 0.5;
  in.tension_min_n = 0.5;
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kTensionsOnly, w, s, in), -1.0 * 1.3 - 0.5 * 1.3);
  in.orientation_error_rad = 0.0;
  in.angular_velocity_error_rad_per_s = 0.0;
  EXPECT_DOUBLE_EQ(CalcReward(RewardKind::kTension, w, s, in), -1.0 * 0.5 - 0.5 * 0.5);
}

}  // namespace
}  // namespace rcdpr::cdpr
