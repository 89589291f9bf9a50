#include "optim/warm_interior_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "optim/slider_prior_solver.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

PriorConfig WithWarmSolver(PriorConfig::WarmSolver warm_solver) {
  PriorConfig config;
  config.warm_solver = warm_solver;
  return config;
}

// Along references, each solver warm-started from its own previous prior as a SliderPriorBlock
// does. The interior-point method makes nearly every warm solve (it hands a few at kinks of kappa
// to Ipopt) and is never worse than Ipopt by more than the tolerance; where both reach the same
// objective (to 1e-7), their sliders agree to 1e-5 m (the optimum is flat to 1e-9 over microns at
// some kinks); and where they differ, the interior-point method found the better optimum (Ipopt
// there took 26 and 88 iterations to a worse point).
TEST(WarmInteriorPoint, FindsIpoptsOptimaOrBetterAlongReferences) {
  const cdpr::CdprConfig config = test::DefaultConfig();
  const cdpr::CdprModel model(config.robot);
  const cdpr::BezierTrajectorySource source(model, config.trajectory);
  SliderPriorSolver interior(model, WithWarmSolver(PriorConfig::WarmSolver::kInteriorPoint));
  SliderPriorSolver ipopt(model, WithWarmSolver(PriorConfig::WarmSolver::kIpopt));
  int solves = 0, by_interior_point = 0, better = 0;
  double largest_same_objective_difference_m = 0.0;
  std::vector<int> iterations;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const cdpr::BezierTrajectory trajectory = source.DrawTrajectory(seed);
    SliderPrior a = interior.SolveCold(trajectory.Evaluate(0.0).pose);
    SliderPrior b = ipopt.SolveCold(trajectory.Evaluate(0.0).pose);
    for (double t = 0.05; t <= trajectory.duration_s(); t += config.simulation.control_period_s) {
      const Eigen::Vector3d pose = trajectory.Evaluate(t).pose;
      a = interior.SolveWarm(pose, a.sliders_m);
      b = ipopt.SolveWarm(pose, b.sliders_m);
      ++solves;
      ASSERT_TRUE(a.converged && b.converged) << "seed " << seed << ", t = " << t << ": " << a.status;
      EXPECT_EQ(b.solver, "ipopt");
      if (a.solver == "interior point") {
        ++by_interior_point;
        iterations.push_back(a.iterations);
      }
      EXPECT_GE(a.objective, b.objective - 1e-8) << "seed " << seed << ", t = " << t;
      if (std::abs(a.objective - b.objective) < 1e-7) {
        largest_same_objective_difference_m =
            std::max(largest_same_objective_difference_m, (a.sliders_m - b.sliders_m).lpNorm<Eigen::Infinity>());
      } else {
        ++better;
      }
    }
  }
  EXPECT_GE(by_interior_point, 0.98 * solves);
  EXPECT_LT(largest_same_objective_difference_m, 1e-5);
  EXPECT_LE(better, 3);
  std::sort(iterations.begin(), iterations.end());
  std::printf(
      "%d warm solves, %d by the interior-point method (iterations: median %d, most %d), %d better than "
      "Ipopt's; equal objectives with sliders within %.3g m\n",
      solves, by_interior_point, iterations[iterations.size() / 2], iterations.back(), better,
      largest_same_objective_difference_m);
}

}  // namespace
}  // namespace rcdpr::optim
