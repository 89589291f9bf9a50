#include "optim/slider_prior_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

TEST(SliderPriorSolver, WarmSolvesAreContinuousAlongATrajectoryWhereTheOptimumIsUnique) {
  const cdpr::CdprConfig config = test::DefaultConfig();
  const cdpr::CdprModel model(config.robot);
  const cdpr::BezierTrajectory trajectory = cdpr::BezierTrajectorySource(model, config.trajectory).DrawTrajectory(5);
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
      EXPECT_GE(near_old.objective, prior.objective - 0.05)
          << "t = " << t << ": a jump although the optimum was unique";
      ++switches;
    }
    previous = prior;
    previous_pose = pose;
  }
  EXPECT_LE(switches, 2);
}

TEST(SliderPriorSolver, WarmStartFallsBackToTheGlobalStageWhenQualityDrops) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  const PriorConfig config;
  // From the middle of the workspace to a pose near its corner, where the best objective is lower
  // by more than config.quality_drop: the warm solve must run the global stage.
  const Eigen::Vector3d middle(0.43, 0.43, 0.0), corner(0.18, 0.18, 0.0);
  const double best_at_corner = SliderPriorSolver(model, config).SolveCold(corner).objective;
  SliderPriorSolver solver(model, config);
  const SliderPrior first = solver.SolveCold(middle);
  ASSERT_LT(best_at_corner, first.objective - config.quality_drop) << "the premise: quality drops";
  const SliderPrior warm = solver.SolveWarm(corner, first.sliders_m);
  EXPECT_TRUE(warm.used_global_search);
  EXPECT_GE(warm.objective, best_at_corner - 1e-6);
  // A small step keeps the quality: no global stage.
  const SliderPrior next = solver.SolveWarm(corner + Eigen::Vector3d(1e-3, 0.0, 0.0), warm.sliders_m);
  EXPECT_FALSE(next.used_global_search);
}

// A cold solve polishes several global candidates; the warm solve after it must start from the
// multipliers of the candidate it returned, not of the one polished last. Re-solving the same pose
// from the returned sliders then stays there in a few iterations, with either warm solver.
TEST(SliderPriorSolver, WarmSolveStartsFromTheMultipliersOfTheReturnedSolution) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  for (const auto warm_solver : {PriorConfig::WarmSolver::kIpopt, PriorConfig::WarmSolver::kInteriorPoint}) {
    PriorConfig config;
    config.warm_solver = warm_solver;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(0.2, 0.66);
    std::vector<int> iterations;
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d pose(coordinate(random), coordinate(random), 0.0);
      SliderPriorSolver solver(model, config);
      const SliderPrior cold = solver.SolveCold(pose);
      const SliderPrior warm = solver.SolveWarm(pose, cold.sliders_m);
      ASSERT_TRUE(warm.converged) << "pose " << pose.transpose() << ": " << warm.status;
      EXPECT_FALSE(warm.used_global_search) << "pose " << pose.transpose();
      EXPECT_LT((warm.sliders_m - cold.sliders_m).norm(), 2e-6) << "pose " << pose.transpose();
      iterations.push_back(warm.iterations);
    }
    std::sort(iterations.begin(), iterations.end());
    // With the multipliers of the candidate polished last, two of these poses took Ipopt 6 and 8;
    // with the right ones it needs at most 4. The interior-point method needs 1 or 2 on 17 poses
    // and 12-16 at three kinks of kappa, where Ipopt's filter line search (with second-order
    // corrections, which it lacks) needs 3-4; its iterations cost microseconds.
    EXPECT_LE(iterations[iterations.size() / 2], 2);
    EXPECT_LE(iterations.back(), warm_solver == PriorConfig::WarmSolver::kIpopt ? 5 : 20);
  }
}

TEST(SliderPriorSolver, RequiresWrenchFeasibilityWhereTheFixedRobotLacksIt) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  SliderPriorSolver solver(model, PriorConfig{});
  const Eigen::Vector3d pose(0.15, 0.15, 0.0);
  ASSERT_LT(model.CalcPoseQuality(pose, Eigen::Vector4d::Zero()).kappa, 0.0);
  const SliderPrior prior = solver.SolveCold(pose);
  EXPECT_GT(prior.kappa, 0.05);  // feasible, with a margin
  EXPECT_GT(prior.lambda, 0.0);
}

// A solver starved of evaluations and iterations finds poor points; what it returns is never
// worse than the fixed robot's sliders (at 0), which it returns instead, saying so.
TEST(SliderPriorSolver, APriorIsNeverWorseThanTheFixedSliders) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  PriorConfig starved;
  starved.global_evaluations = 9;
  starved.global_starts = 1;
  starved.ipopt_max_iterations = 1;
  SliderPriorSolver solver(model, starved);
  const QualityWeights weights = starved.weights;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.2, 0.66), angle(-0.1, 0.1);
  int fixed_returned = 0;
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d pose(coordinate(random), coordinate(random), angle(random));
    const cdpr::PoseQuality at_fixed = model.CalcPoseQuality(pose, Eigen::Vector4d::Zero());
    const double fixed_objective = weights.kappa * at_fixed.kappa + weights.lambda * at_fixed.lambda;
    const SliderPrior prior = i % 2 == 0 ? solver.SolveCold(pose) : solver.SolveWarm(pose, previous);
    EXPECT_GE(prior.objective, fixed_objective) << "pose " << pose.transpose() << ": " << prior.solver;
    if (prior.solver == "fixed sliders") {
      ++fixed_returned;
      EXPECT_EQ(prior.sliders_m, Eigen::Vector4d::Zero());
      EXPECT_NE(prior.status.find("no solver found a point better than the fixed sliders"), std::string::npos);
    }
    previous = prior.sliders_m;
  }
  EXPECT_GT(fixed_returned, 0);  // the starved solver did fall below the fixed sliders
}

}  // namespace
}  // namespace rcdpr::optim
