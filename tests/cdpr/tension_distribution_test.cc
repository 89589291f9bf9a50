#include "cdpr/controllers/tension_distribution.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

// The brute-force answer: scan the null-space coordinate, coarsely over [-20, 20] and then finely
// around the best coarse point; among admissible tensions keep the smallest norm, or, when none is
// admissible, the least squared violation of the limits.
Eigen::Vector4d BruteForce(const CdprModel& model, const TensionInterval& interval, bool* feasible) {
  const double low = model.parameters().tension_min_n, high = model.parameters().tension_max_n;
  auto violation = [&](double alpha) {
    const Eigen::Vector4d tau = interval.particular + alpha * interval.null_vector;
    return (low - tau.array()).cwiseMax(0.0).square().sum() + (tau.array() - high).cwiseMax(0.0).square().sum();
  };
  auto norm = [&](double alpha) { return (interval.particular + alpha * interval.null_vector).norm(); };
  // Ranks alpha by (violation, norm): feasible points by norm, infeasible ones by violation.
  auto better = [&](double a, double b) {
    const double va = violation(a), vb = violation(b);
    if (va == 0.0 && vb == 0.0) return norm(a) < norm(b);
    return va < vb;
  };
  double best = -20.0;
  for (double alpha = -20.0; alpha <= 20.0; alpha += 1e-2) {
    if (better(alpha, best)) best = alpha;
  }
  const double centre = best;
  for (double alpha = centre - 0.02; alpha <= centre + 0.02; alpha += 1e-6) {
    if (better(alpha, best)) best = alpha;
  }
  *feasible = violation(best) == 0.0;
  return (interval.particular + best * interval.null_vector).cwiseMax(low).cwiseMin(high);
}

TEST(TensionDistribution, MatchesBruteForceOnRandomWrenchesAndPoses) {
  const CdprModel model(test::DefaultConfig().robot);
  const TensionDistribution distribution(model);
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> position(0.3, 0.56), slider(0.0, 0.2);
  std::normal_distribution<double> force(0.0, 0.3);
  int feasible_cases = 0, infeasible_cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Vector3d pose(position(engine), position(engine), 0.0);
    const Eigen::Vector4d sliders(slider(engine), slider(engine), slider(engine), slider(engine));
    const PullingMap p = model.CalcPullingMap(pose, sliders);
    const Eigen::Vector3d wrench(force(engine), force(engine), 0.02 * force(engine));
    const TensionInterval interval = model.CalcTensionInterval(p, wrench);
    if (interval.degenerate) continue;
    bool feasible = false;
    const Eigen::Vector4d expected = BruteForce(model, interval, &feasible);
    const TensionSolution solution = distribution.Solve(p, wrench);
    ASSERT_EQ(solution.feasible, feasible) << "trial " << trial;
    EXPECT_LT((solution.tensions_n - expected).cwiseAbs().maxCoeff(), 1e-5) << "trial " << trial;
    if (feasible) {
      EXPECT_LT((p * solution.tensions_n - wrench).norm(), 1e-9);
      ++feasible_cases;
    } else {
      ++infeasible_cases;
    }
  }
  EXPECT_GT(feasible_cases, 10);
  EXPECT_GT(infeasible_cases, 10);
}

TEST(TensionDistribution, HoldsThePlatformAtTheCentreWithMinimumTensions) {
  const CdprModel model(test::DefaultConfig().robot);
  const TensionSolution solution = TensionDistribution(model).Solve(
      model.CalcPullingMap({0.43, 0.43, 0.0}, Eigen::Vector4d::Zero()), Eigen::Vector3d::Zero());
  ASSERT_TRUE(solution.feasible);
  EXPECT_NEAR(solution.tensions_n.minCoeff(), model.parameters().tension_min_n, 1e-12);
  // The default robot: balanced tensions near the centre are 0.5-0.9 N.
  EXPECT_LT(solution.tensions_n.maxCoeff(), 0.9);
}

}  // namespace
}  // namespace rcdpr::cdpr
