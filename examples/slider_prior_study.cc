// What the slider priors buy in closed loop: the model-based controller (computed torque) with the
// sliders fixed at 0 and with the Ipopt slider priors (started at the initial-point optimum), on the
// same seeded random references, in parallel on all cores (the Ipopt solves themselves are serialised:
// MUMPS is not thread-safe). Prints, over the trajectories, kappa and lambda as realised in closed
// loop (true pose, sliders after the speed clamp), at the reference (the commanded sliders at the
// desired pose) and in between (the realised sliders at the desired pose), the share of wrench-feasible samples, the
// position RMSE and the mean tension.
//   slider_prior_study [trajectories (default 100)] [config (default: the shipped default.yaml)]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "optim/prior_episode.h"

using namespace rcdpr;

namespace {

struct Result {
  cdpr::EpisodeMetrics metrics;
  double reference_kappa = 0.0;  // kappa(x_d, commanded sliders), mean over the log
  double reference_lambda = 0.0;
  double clamped_kappa = 0.0;  // kappa(x_d, realised sliders): the reference with the clamp's lag
};

Result Run(const cdpr::CdprConfig& config, const optim::PriorConfig& prior_config, bool priors, std::uint64_t seed) {
  const cdpr::CdprModel model(config.robot);
  const systems::VectorLog log = optim::RunComputedTorqueEpisode(config, prior_config, priors, seed);
  Result result{cdpr::CalcEpisodeMetrics(log)};
  const auto data = log.data();
  for (Eigen::Index k = 0; k < data.cols(); ++k) {
    const Eigen::Vector3d desired = data.col(k).segment<3>(cdpr::ClosedLoop::LogRow("x_d"));
    const cdpr::PoseQuality q =
        model.CalcPoseQuality(desired, data.col(k).segment<4>(cdpr::ClosedLoop::LogRow("ls_cmd1")));
    result.reference_kappa += q.kappa / data.cols();
    result.reference_lambda += q.lambda / data.cols();
    result.clamped_kappa +=
        model.CalcPoseQuality(desired, data.col(k).segment<4>(cdpr::ClosedLoop::LogRow("ls1"))).kappa / data.cols();
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string path = argc > 2 ? argv[2] : std::string(RCDPR_SOURCE_DIR) + "/examples/config/default.yaml";
  const systems::ConfigFile file = systems::ConfigFile::Load(path);
  const cdpr::CdprConfig config = cdpr::ReadCdprConfig(file);
  const optim::PriorConfig prior_config = optim::ReadPriorConfig(file);
  std::vector<Result> fixed(count), priors(count);
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      for (int i = static_cast<int>(w); i < count; i += static_cast<int>(workers)) {
        fixed[i] = Run(config, prior_config, false, 2000 + i);
        priors[i] = Run(config, prior_config, true, 2000 + i);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  auto mean = [count](const std::vector<Result>& runs, double cdpr::EpisodeMetrics::*field) {
    double sum = 0.0;
    for (const auto& run : runs) sum += run.metrics.*field;
    return sum / count;
  };
  auto mean_reference = [count](const std::vector<Result>& runs, double Result::*field) {
    double sum = 0.0;
    for (const auto& run : runs) sum += run.*field;
    return sum / count;
  };
  std::printf("%d trajectories, computed torque, noise on:\n", count);
  std::printf("%-22s %12s %12s\n", "", "fixed", "priors");
  std::printf("%-22s %12.4f %12.4f\n", "kappa at reference", mean_reference(fixed, &Result::reference_kappa),
              mean_reference(priors, &Result::reference_kappa));
  std::printf("%-22s %12.4f %12.4f\n", "lambda at reference", mean_reference(fixed, &Result::reference_lambda),
              mean_reference(priors, &Result::reference_lambda));
  std::printf("%-22s %12.4f %12.4f\n", "kappa, clamped sliders", mean_reference(fixed, &Result::clamped_kappa),
              mean_reference(priors, &Result::clamped_kappa));
  std::printf("%-22s %12.4f %12.4f\n", "mean kappa", mean(fixed, &cdpr::EpisodeMetrics::mean_kappa),
              mean(priors, &cdpr::EpisodeMetrics::mean_kappa));
  std::printf("%-22s %12.4f %12.4f\n", "min kappa", mean(fixed, &cdpr::EpisodeMetrics::min_kappa),
              mean(priors, &cdpr::EpisodeMetrics::min_kappa));
  std::printf("%-22s %12.4f %12.4f\n", "mean lambda", mean(fixed, &cdpr::EpisodeMetrics::mean_lambda),
              mean(priors, &cdpr::EpisodeMetrics::mean_lambda));
  std::printf("%-22s %12.4f %12.4f\n", "feasible share", mean(fixed, &cdpr::EpisodeMetrics::feasible_share),
              mean(priors, &cdpr::EpisodeMetrics::feasible_share));
  std::printf("%-22s %12.4f %12.4f\n", "position RMSE [mm]", mean(fixed, &cdpr::EpisodeMetrics::position_rmse_mm),
              mean(priors, &cdpr::EpisodeMetrics::position_rmse_mm));
  std::printf("%-22s %12.4f %12.4f\n", "mean tension [N]", mean(fixed, &cdpr::EpisodeMetrics::mean_tension_n),
              mean(priors, &cdpr::EpisodeMetrics::mean_tension_n));
  return 0;
}
