#include "diagrams/episode_metrics.h"

#include <cmath>
#include <stdexcept>

#include "diagrams/closed_loop.h"

namespace rcdpr::diagrams {
namespace {

// Rows of the ClosedLoop log.
const int kDesiredPose = ClosedLoop::LogRow("x_d"), kDesiredVelocity = ClosedLoop::LogRow("vx_d"),
          kPose = ClosedLoop::LogRow("x"), kVelocity = ClosedLoop::LogRow("vx"), kTensions = ClosedLoop::LogRow("tau1"),
          kKappa = ClosedLoop::LogRow("kappa"), kLambda = ClosedLoop::LogRow("lambda");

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
    rate_squares += ((data.col(k).segment<4>(kTensions) - data.col(k - 1).segment<4>(kTensions)) / dt).squaredNorm() / 4.0;
  }
  m.tension_rate_rms_n_per_s = std::sqrt(rate_squares / static_cast<double>(n - 1));
  return m;
}

std::vector<std::pair<std::string, double>> NamedMetrics(const EpisodeMetrics& m) {
  return {{"duration_s", m.duration_s},
          {"rmse_mm", m.position_rmse_mm},
          {"velocity_rmse_mm_per_s", m.velocity_rmse_mm_per_s},
          {"max_error_mm", m.max_position_error_mm},
          {"mean_kappa", m.mean_kappa},
          {"min_kappa", m.min_kappa},
          {"mean_lambda", m.mean_lambda},
          {"feasible_share", m.feasible_share},
          {"mean_tension_n", m.mean_tension_n},
          {"tension_rate_rms_n_per_s", m.tension_rate_rms_n_per_s}};
}

}  // namespace rcdpr::diagrams
