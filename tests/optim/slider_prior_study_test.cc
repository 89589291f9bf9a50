// The slider priors' two studies: optimality against a brute-force grid on 200 poses, and what the
// priors buy in closed loop. Minutes under AddressSanitizer (Ipopt's allocations go through its
// allocator), so this binary is labelled "slow" and the sanitizer preset skips it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cdpr/closed_loop/episode_metrics.h"
#include "optim/prior_episode.h"
#include "optim/slider_prior_solver.h"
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
  const cdpr::CdprConfig config = test::DefaultConfig();
  const cdpr::CdprModel model(config.robot);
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

// The metrics of one closed-loop run.
cdpr::EpisodeMetrics RunClosedLoop(const cdpr::CdprConfig& config, bool priors, std::uint64_t seed) {
  return cdpr::CalcEpisodeMetrics(RunComputedTorqueEpisode(config, PriorConfig{}, priors, seed));
}

TEST(SliderPriorBlock, PriorsRaiseManipulabilityAndTheWorstKappaInClosedLoop) {
  const cdpr::CdprConfig config = test::DefaultConfig();
  constexpr int kTrajectories = 12;  // the 100-trajectory figure is in the README (prior_bench)
  cdpr::EpisodeMetrics fixed, priors;
  for (int seed = 0; seed < kTrajectories; ++seed) {
    const auto f = RunClosedLoop(config, false, 1000 + seed);
    const auto p = RunClosedLoop(config, true, 1000 + seed);
    fixed.mean_kappa += f.mean_kappa / kTrajectories;
    priors.mean_kappa += p.mean_kappa / kTrajectories;
    fixed.min_kappa += f.min_kappa / kTrajectories;
    priors.min_kappa += p.min_kappa / kTrajectories;
    fixed.mean_lambda += f.mean_lambda / kTrajectories;
    priors.mean_lambda += p.mean_lambda / kTrajectories;
    fixed.feasible_share += f.feasible_share / kTrajectories;
    priors.feasible_share += p.feasible_share / kTrajectories;
  }
  std::printf(
      "over %d trajectories, fixed vs priors: mean kappa %.3f vs %.3f, min kappa %.3f vs %.3f, mean lambda "
      "%.3f vs %.3f, feasible share %.3f vs %.3f\n",
      kTrajectories, fixed.mean_kappa, priors.mean_kappa, fixed.min_kappa, priors.min_kappa, fixed.mean_lambda,
      priors.mean_lambda, fixed.feasible_share, priors.feasible_share);
  // With equal weights the sliders buy mostly manipulability, and lift the worst kappa, while mean
  // kappa stays where the fixed robot has it (over 100 trajectories: 0.522 vs 0.524, see
  // examples/slider_prior_study). Wrench feasibility must not suffer.
  EXPECT_GT(priors.min_kappa, fixed.min_kappa + 0.02);
  EXPECT_GT(priors.mean_lambda, fixed.mean_lambda + 0.1);
  EXPECT_GE(priors.feasible_share, fixed.feasible_share);
}

}  // namespace
}  // namespace rcdpr::optim
