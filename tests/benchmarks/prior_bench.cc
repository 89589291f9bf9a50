// Slider-prior solve times: warm-started along reference trajectories (every control step; by the
// interior-point method and by Ipopt alone, side by side), cold
// (global stage, multistart, Ipopt), and the brute-force grid the tests compare against, each as
// median and 95th percentile of single solves (counters median_ms and p95_ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "cdpr/config/cdpr_config.h"
#include "optim/slider_prior_solver.h"

namespace rcdpr {
namespace {

const cdpr::CdprConfig& Config() {
  static const cdpr::CdprConfig config =
      cdpr::LoadCdprConfig(std::string(RCDPR_SOURCE_DIR) + "/examples/config/default.yaml");
  return config;
}

void Report(benchmark::State& state, std::vector<double> milliseconds) {
  std::sort(milliseconds.begin(), milliseconds.end());
  state.counters["median_ms"] = milliseconds[milliseconds.size() / 2];
  state.counters["p95_ms"] = milliseconds[static_cast<std::size_t>(0.95 * (milliseconds.size() - 1))];
  state.counters["solves"] = static_cast<double>(milliseconds.size());
}

template <class F>
double TimeMs(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Warm solves by the configured solver: WarmInteriorPoint (the default), or Ipopt alone (the
// first stage's, BM_WarmSolveAlongTrajectoriesIpopt), on the same 20 references.
void WarmSolvesAlongTrajectories(benchmark::State& state, optim::PriorConfig::WarmSolver warm_solver) {
  const cdpr::CdprModel model(Config().robot);
  const cdpr::BezierTrajectorySource source(model, Config().trajectory);
  optim::PriorConfig config;
  config.warm_solver = warm_solver;
  optim::SliderPriorSolver solver(model, config);
  std::vector<double> times;
  int global_searches = 0, by_ipopt = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const cdpr::BezierTrajectory trajectory = source.DrawTrajectory(seed);
      optim::SliderPrior prior = solver.SolveCold(trajectory.Evaluate(0.0).pose);
      for (double t = 0.05; t <= trajectory.duration_s(); t += Config().simulation.control_period_s) {
        const Eigen::Vector3d pose = trajectory.Evaluate(t).pose;
        times.push_back(TimeMs([&] { prior = solver.SolveWarm(pose, prior.sliders_m); }));
        global_searches += prior.used_global_search ? 1 : 0;
        by_ipopt += prior.solver == "ipopt" ? 1 : 0;
      }
    }
  }
  state.counters["global_searches"] = global_searches;
  state.counters["ipopt_solves"] = by_ipopt;
  double total = 0.0;
  for (double t : times) total += t;
  state.counters["mean_ms"] = total / static_cast<double>(times.size());
  Report(state, times);
}
void BM_WarmSolveAlongTrajectories(benchmark::State& state) {
  WarmSolvesAlongTrajectories(state, optim::PriorConfig::WarmSolver::kInteriorPoint);
}
BENCHMARK(BM_WarmSolveAlongTrajectories)->Iterations(1)->Unit(benchmark::kMillisecond);
void BM_WarmSolveAlongTrajectoriesIpopt(benchmark::State& state) {
  WarmSolvesAlongTrajectories(state, optim::PriorConfig::WarmSolver::kIpopt);
}
BENCHMARK(BM_WarmSolveAlongTrajectoriesIpopt)->Iterations(1)->Unit(benchmark::kMillisecond);

std::vector<Eigen::Vector3d> RandomPoses(int count) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> position(0.15, 0.71);
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i < count; ++i) poses.emplace_back(position(engine), position(engine), 0.0);
  return poses;
}

void BM_ColdSolve(benchmark::State& state) {
  const cdpr::CdprModel model(Config().robot);
  optim::SliderPriorSolver solver(model, optim::PriorConfig{});
  std::vector<double> times;
  for (auto _ : state) {
    for (const Eigen::Vector3d& pose : RandomPoses(50)) times.push_back(TimeMs([&] { solver.SolveCold(pose); }));
  }
  Report(state, times);
}
BENCHMARK(BM_ColdSolve)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_BruteForceGrid(benchmark::State& state) {
  const cdpr::CdprModel model(Config().robot);
  std::vector<double> times;
  for (auto _ : state) {
    for (const Eigen::Vector3d& pose : RandomPoses(20)) {
      const optim::SliderQuality quality(model, pose, {});
      times.push_back(TimeMs([&] {
        double best = -1e300;
        constexpr int kGrid = 13;
        for (int a = 0; a < kGrid; ++a)
          for (int b = 0; b < kGrid; ++b)
            for (int c = 0; c < kGrid; ++c)
              for (int d = 0; d < kGrid; ++d) {
                best = std::max(best, quality.Objective(Eigen::Vector4d(a, b, c, d) * 0.57 / (kGrid - 1)));
              }
        benchmark::DoNotOptimize(best);
      }));
    }
  }
  Report(state, times);
}
BENCHMARK(BM_BruteForceGrid)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rcdpr

BENCHMARK_MAIN();
