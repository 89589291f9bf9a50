#include "cdpr/model/bezier_trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

const std::vector<Eigen::Vector2d> kWaypoints = {{0.4, 0.4}, {0.5, 0.45}, {0.48, 0.55}, {0.38, 0.5}};

TEST(BezierTrajectory, PassesThroughItsWaypointsAtRestAtBothEnds) {
  const auto trajectory = BezierTrajectory::ThroughWaypoints(kWaypoints, 0.1);
  EXPECT_TRUE(trajectory.Evaluate(0.0).pose.head<2>().isApprox(kWaypoints.front()));
  EXPECT_TRUE(trajectory.Evaluate(trajectory.duration_s()).pose.head<2>().isApprox(kWaypoints.back()));
  EXPECT_EQ(trajectory.Evaluate(0.0).velocity.norm(), 0.0);
  EXPECT_NEAR(trajectory.Evaluate(trajectory.duration_s() - 1e-9).velocity.norm(), 0.0, 1e-9);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(trajectory.waypoint(k).isApprox(kWaypoints[k]));
  const TrajectorySample after = trajectory.Evaluate(trajectory.duration_s() + 1.0);
  EXPECT_TRUE(after.pose.head<2>().isApprox(kWaypoints.back()));
  EXPECT_EQ(after.velocity.norm() + after.acceleration.norm() + after.pose[2], 0.0);
}

TEST(BezierTrajectory, VelocityAndAccelerationMatchFiniteDifferences) {
  const auto trajectory = BezierTrajectory::ThroughWaypoints(kWaypoints, 0.1);
  constexpr double h = 1e-6;
  for (double t = 0.01; t < trajectory.duration_s() - 0.01; t += 0.0371) {
    const TrajectorySample s = trajectory.Evaluate(t);
    const TrajectorySample ahead = trajectory.Evaluate(t + h), behind = trajectory.Evaluate(t - h);
    EXPECT_LT((s.velocity - (ahead.pose - behind.pose) / (2 * h)).norm(), 1e-8) << "t = " << t;
    // Acceleration jumps at waypoints (C1 only): skip differences that straddle one.
    const bool straddles = (ahead.acceleration - behind.acceleration).norm() > 1e-3;
    if (!straddles) {
      EXPECT_LT((s.acceleration - (ahead.velocity - behind.velocity) / (2 * h)).norm(), 1e-6) << "t = " << t;
    }
  }
}

TEST(BezierTrajectory, IsC1AcrossSegments) {
  const auto trajectory = BezierTrajectory::ThroughWaypoints(kWaypoints, 0.1);
  const Eigen::VectorXd& data = trajectory.flat_data();
  for (int k = 1; k < 3; ++k) {
    const double t = data[1 + k];
    const TrajectorySample before = trajectory.Evaluate(t - 1e-10), after = trajectory.Evaluate(t + 1e-10);
    EXPECT_LT((before.pose - after.pose).norm(), 1e-10);
    EXPECT_LT((before.velocity - after.velocity).norm(), 1e-8) << "waypoint " << k;
  }
}

TEST(BezierTrajectory, PeakSpeedEqualsTheLimit) {
  for (double limit : {0.05, 0.1, 0.3}) {
    const auto trajectory = BezierTrajectory::ThroughWaypoints(kWaypoints, limit);
    double peak = 0.0;
    for (double t = 0.0; t <= trajectory.duration_s(); t += 1e-4)
      peak = std::max(peak, trajectory.Evaluate(t).velocity.norm());
    EXPECT_NEAR(peak, limit, 1e-6 * limit);
    EXPECT_LE(peak, limit * (1.0 + 1e-9));
  }
}

TEST(BezierTrajectory, RoundTripsThroughFlatDataAndRejectsGarbage) {
  const auto trajectory = BezierTrajectory::ThroughWaypoints(kWaypoints, 0.1);
  const auto copy = BezierTrajectory::FromFlatData(trajectory.flat_data());
  EXPECT_EQ(copy.Evaluate(1.0).pose, trajectory.Evaluate(1.0).pose);
  EXPECT_THROW(BezierTrajectory::FromFlatData(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THAT(
      [] {
        BezierTrajectory::ThroughWaypoints({{0.1, 0.1}, {0.1, 0.1}}, 0.1);
      },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("waypoints 0 and 1 coincide")));
}

TEST(BezierTrajectorySource, DrawsAdmissibleReproducibleTrajectories) {
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  const BezierTrajectorySource source(model, config.trajectory);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const BezierTrajectory trajectory = source.DrawTrajectory(seed);
    EXPECT_EQ(trajectory.num_waypoints(), config.trajectory.num_waypoints);
    EXPECT_NEAR(trajectory.CalcPeakSpeed(), config.trajectory.peak_speed_m_per_s, 1e-9);
    for (int k = 1; k < trajectory.num_waypoints(); ++k) {
      const double spacing = (trajectory.waypoint(k) - trajectory.waypoint(k - 1)).norm();
      EXPECT_GE(spacing, config.trajectory.spacing_min_m - 1e-12);
      EXPECT_LE(spacing, config.trajectory.spacing_max_m + 1e-12);
    }
    for (double t = 0.0; t <= trajectory.duration_s(); t += 0.01) {
      const Eigen::Vector3d pose = trajectory.Evaluate(t).pose;
      EXPECT_GT(model.CalcPoseQuality(pose, Eigen::Vector4d::Zero()).kappa, config.trajectory.kappa_margin);
    }
    EXPECT_EQ(source.DrawTrajectory(seed).flat_data(), trajectory.flat_data());
  }
  EXPECT_NE(source.DrawTrajectory(1).flat_data(), source.DrawTrajectory(2).flat_data());
}

TEST(BezierTrajectorySource, OutputsFollowTheContextsTrajectory) {
  const CdprConfig config = test::DefaultConfig();
  const BezierTrajectorySource source(CdprModel(config.robot), config.trajectory);
  auto context = source.CreateDefaultContext();
  context->SetRandomSeed(9);
  const BezierTrajectory trajectory = source.DrawTrajectory(9);
  EXPECT_EQ(source.GetDuration(*context), trajectory.duration_s());
  context->SetTime(1.3);
  EXPECT_EQ(source.GetOutputPort("pose").Eval(*context), trajectory.Evaluate(1.3).pose);
  EXPECT_EQ(source.GetOutputPort("velocity").Eval(*context), trajectory.Evaluate(1.3).velocity);
  EXPECT_EQ(source.GetOutputPort("acceleration").Eval(*context), trajectory.Evaluate(1.3).acceleration);
  context->SetRandomSeed(10);  // a new draw invalidates the cached outputs
  EXPECT_EQ(source.GetOutputPort("pose").Eval(*context), source.DrawTrajectory(10).Evaluate(1.3).pose);
}

}  // namespace
}  // namespace rcdpr::cdpr
