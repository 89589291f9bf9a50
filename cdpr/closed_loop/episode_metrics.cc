#include "cdpr/closed_loop/episode_metrics.h"

#include <cmath>
#include <stdexcept>

#include "cdpr/closed_loop/closed_loop.h"
#include "systems/math/constants.h"

namespace rcdpr::cdpr {
namespace {

// Rows of the ClosedLoop log.
const int kDesiredPose = ClosedLoop::LogRow("x_d"), kDesiredVelocity = ClosedLoop::LogRow("vx_d"),
          kPose = ClosedLoop::LogRow("x"), kVelocity = ClosedLoop::LogRow("vx"), kTensions = ClosedLoop::LogRow("tau1"),
          kKappa = ClosedLoop::LogRow("kappa"), kLambda = ClosedLoop::LogRow("lambda"),
          kOrientation = ClosedLoop::LogRow("phi"), kDesiredOrientation = ClosedLoop::LogRow("phi_d");

}  // namespace

EpisodeMetrics CalcEpisodeMetrics(const systems::VectorLog& log) {
  const int rows = static_cast<int>(ClosedLoop::LogColumnNames().size());
  if (log.size() != rows || log.num_samples() < 2) {
    throw std::invalid_argument("CalcEpisodeMetrics: needs a closed-loop log of " + std::to_string(rows) +
                                " signals and at least 2 samples, got " + std::to_string(log.size()) + " signals and " +
                                std::to_string(log.num_samples()) + " samples");
  }
  const Eigen::Map<const Eigen::MatrixXd> data = log.data();
  const Eigen::Map<const Eigen::VectorXd> times = log.sample_times();
  const Eigen::Index n = data.cols();
  EpisodeMetrics m;
  m.duration_s = times[n - 1] - times[0];
  const Eigen::VectorXd position_error =
      (data.middleRows(kPose, 2) - data.middleRows(kDesiredPose, 2)).colwise().norm().transpose();
  const Eigen::VectorXd velocity_error =
      (data.middleRows(kVelocity, 2) - data.middleRows(kDesiredVelocity, 2)).colwise().norm().transpose();
  m.position_rmse_mm = 1e3 * std::sqrt(position_error.squaredNorm() / n);
  m.velocity_rmse_mm_per_s = 1e3 * std::sqrt(velocity_error.squaredNorm() / n);
  m.max_position_error_mm = 1e3 * position_error.maxCoeff();
  m.mean_kappa = data.row(kKappa).mean();
  m.min_kappa = data.row(kKappa).minCoeff();
  m.mean_lambda = data.row(kLambda).mean();
  m.feasible_share = static_cast<double>((data.row(kKappa).array() > 0.0).count()) / n;
  m.mean_tension_n = data.middleRows(kTensions, 4).mean();
  double rate_squares = 0.0;
  for (Eigen::Index k = 1; k < n; ++k) {
    const double dt = times[k] - times[k - 1];
    rate_squares +=
        ((data.col(k).segment<4>(kTensions) - data.col(k - 1).segment<4>(kTensions)) / dt).squaredNorm() / 4.0;
  }
  m.tension_rate_rms_n_per_s = std::sqrt(rate_squares / static_cast<double>(n - 1));
  const Eigen::VectorXd orientation_error = (data.row(kOrientation) - data.row(kDesiredOrientation)).transpose();
  constexpr double kDegrees = 180.0 / systems::kPi;
  m.orientation_rms_deg = kDegrees * std::sqrt(orientation_error.squaredNorm() / n);
  m.max_orientation_error_deg = kDegrees * orientation_error.cwiseAbs().maxCoeff();
  return m;
}

const std::vector<EpisodeMetricInfo>& EpisodeMetricList() {
  static const std::vector<EpisodeMetricInfo> list = {
      {"duration_s", "", &EpisodeMetrics::duration_s, false},
      {"rmse_mm", "pos RMSE mm", &EpisodeMetrics::position_rmse_mm, true},
      {"velocity_rmse_mm_per_s", "vel RMSE mm/s", &EpisodeMetrics::velocity_rmse_mm_per_s, true},
      {"max_error_mm", "max err mm", &EpisodeMetrics::max_position_error_mm, true},
      {"mean_kappa", "mean kappa", &EpisodeMetrics::mean_kappa, false},
      {"min_kappa", "min kappa", &EpisodeMetrics::min_kappa, false},
      {"mean_lambda", "mean lambda", &EpisodeMetrics::mean_lambda, false},
      {"feasible_share", "kappa>0 share", &EpisodeMetrics::feasible_share, false},
      {"mean_tension_n", "mean tau N", &EpisodeMetrics::mean_tension_n, false},
      {"tension_rate_rms_n_per_s", "tau rate N/s", &EpisodeMetrics::tension_rate_rms_n_per_s, false},
      {"phi_rms_deg", "phi RMS deg", &EpisodeMetrics::orientation_rms_deg, false},
      {"max_phi_deg", "max phi deg", &EpisodeMetrics::max_orientation_error_deg, false}};
  return list;
}

std::vector<std::pair<std::string, double>> NamedMetrics(const EpisodeMetrics& metrics) {
  std::vector<std::pair<std::string, double>> named;
  for (const EpisodeMetricInfo& info : EpisodeMetricList()) named.emplace_back(info.name, metrics.*info.member);
  return named;
}

}  // namespace rcdpr::cdpr
