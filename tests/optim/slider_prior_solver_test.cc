#include "optim/slider_prior_solver.h"

#include <random>

#include <gtest/gtest.h>

#include "systems/cdpr/bezier_trajectory_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

// The best sliders by brute force, independent of the solver: a 9^4 grid over the travel, then a
// compass search (coordinate steps, halved when none improves) from the three best grid points.
double BruteForceBest(const SliderQuality& quality, double travel_m) {
  constexpr int kGrid = 9;
  std::vector<std::pair<double, Eigen::Vector4d>> points;
  for (int a = 0; a < kGrid; ++a)
    for (int b = 0; b < kGrid; ++b)
      for (int c = 0; c < kGrid; ++c)
        for (int d = 0; d < kGrid; ++d) {
          const Eigen::Vector4d l = Eigen::Vector4d(a, b, c, d) * travel_m / (kGrid - 1);
          points.emplace_back(quality.Objective(l), l);
        }
  std::partial_sort(points.begin(), points.begin() + 3, points.end(),
                    [](const auto& x, const auto& y) { return x.first > y.first; });
  double best = points.front().first;
  for (int start = 0; start < 3; ++start) {
    Eigen::Vector4d l = points[start].second;
    double value = points[start].first;
    for (double step = travel_m / (kGrid - 1); step > 1e-7;) {
      bool improved = false;
      for (int i = 0; i < 4 && !improved; ++i) {
        for (double sign : {-1.0, 1.0}) {
          Eigen::Vector4d moved = l;
          moved[i] = std::clamp(moved[i] + sign * step, 0.0, travel_m);
          const double v = quality.Objective(moved);
          if (v > value + 1e-12) {
            value = v;
            l = moved;
            improved = true;
            break;
          }
        }
      }
      if (!improved) step *= 0.5;
    }
    best = std::max(best, value);
  }
  return best;
}

TEST(SliderPriorSolver, MatchesARefinedBruteForceGridOn200RandomPoses) {
  const systems::CdprConfig config = test::DefaultConfig();
  const systems::CdprModel model(config.robot);
  SliderPriorSolver solver(model, PriorConfig{});
  std::mt19937_64 engine(2026);
  std::uniform_real_distribution<double> position(0.15, 0.71);
  double worst_gap = 0.0;
  int feasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d pose(position(engine), position(engine), 0.0);
    const SliderPrior prior = solver.SolveCold(pose);
    const double best = BruteForceBest(SliderQuality(model, pose, {}), config.robot.slider_max_m);
    worst_gap = std::max(worst_gap, best - prior.objective);
    EXPECT_GE(prior.objective, best - 1e-3) << "pose " << pose.transpose() << ": " << prior.status;
    if (prior.kappa > 0.0) ++feasible;
  }
  std::printf("worst gap below the refined grid over 200 poses: %.3g\n", worst_gap);
  EXPECT_EQ(feasible, 200);  // the sliders make every pose of the interior wrench feasible
}

TEST(SliderPriorSolver, WarmSolvesAreContinuousAlongATrajectoryWhereTheOptimumIsUnique) {
  const systems::CdprConfig config = test::DefaultConfig();
  const systems::CdprModel model(config.robot);
  const systems::BezierTrajectory trajectory =
      systems::BezierTrajectorySource(model, config.trajectory).DrawTrajectory(5);
  SliderPriorSolver solver(model, PriorConfig{});
  Eigen::Vector3d previous_pose = trajectory.Evaluate(0.0).pose;
  SliderPrior previous = solver.SolveCold(previous_pose);
  int switches = 0;
  for (double t = 0.05; t <= trajectory.duration_s(); t += 0.05) {
    const Eigen::Vector3d pose = trajectory.Evaluate(t).pose;
    const SliderPrior prior = solver.SolveWarm(pose, previous.sliders_m);
    ASSERT_TRUE(prior.converged) << "t = " << t << ": " << prior.status;
    const double moved_m = (pose - previous_pose).norm();
    const double jump_m = (prior.sliders_m - previous.sliders_m).norm();
    if (jump_m > 30.0 * moved_m + 1e-4) {
      // A jump is allowed only between optima of (nearly) equal quality: the optimum near the old
      // sliders is no better than the new one.
      const SliderPrior near_old = SliderPriorSolver(model, PriorConfig{}).Polish(pose, previous.sliders_m);
      EXPECT_LE(near_old.objective, prior.objective + 1e-6) << "t = " << t;
      EXPECT_GE(near_old.objective, prior.objective - 0.05) << "t = " << t << ": a jump although the optimum was unique";
      ++switches;
    }
    previous = prior;
    previous_pose = pose;
  }
  EXPECT_LE(switches, 2);
}

TEST(SliderPriorSolver, WarmStartFallsBackToTheGlobalStageWhenQualityDrops) {
  const systems::CdprModel model(test::DefaultConfig().robot);
  SliderPriorSolver solver(model, PriorConfig{});
  const Eigen::Vector3d pose(0.3, 0.35, 0.0);
  const SliderPrior cold = solver.SolveCold(pose);
  // A bad warm start (all sliders at the far end of their rails) leads Ipopt to a poorer optimum or
  // none; the drop in quality sends the solver back to the global stage.
  const SliderPrior warm = solver.SolveWarm(pose, Eigen::Vector4d::Constant(0.57));
  EXPECT_GE(warm.objective, cold.objective - 1e-6);
  EXPECT_TRUE(warm.used_global_search || warm.objective >= cold.objective - 1e-6);
}

TEST(SliderPriorSolver, RequiresWrenchFeasibilityWhereTheFixedRobotLacksIt) {
  const systems::CdprModel model(test::DefaultConfig().robot);
  SliderPriorSolver solver(model, PriorConfig{});
  const Eigen::Vector3d pose(0.15, 0.15, 0.0);
  ASSERT_LT(model.CalcPoseQuality(pose, Eigen::Vector4d::Zero()).kappa, 0.0);
  const SliderPrior prior = solver.SolveCold(pose);
  EXPECT_GT(prior.kappa, 0.05);  // feasible, with a margin
  EXPECT_GT(prior.lambda, 0.0);
}

}  // namespace
}  // namespace rcdpr::optim
