#include "cdpr/model/bezier_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::cdpr {
namespace {

int WaypointCount(const Eigen::VectorXd& data) { return static_cast<int>(data[0]); }
double WaypointTime(const Eigen::VectorXd& data, int k) { return data[1 + k]; }
Eigen::Vector2d ControlPoint(const Eigen::VectorXd& data, int segment, int k) {
  const int base = 1 + WaypointCount(data) + 8 * segment + 2 * k;
  return {data[base], data[base + 1]};
}

// Speed |B'(s)| / T on one segment at curve parameter s.
double SegmentSpeed(const Eigen::VectorXd& data, int segment, double s) {
  const Eigen::Vector2d p0 = ControlPoint(data, segment, 0), p1 = ControlPoint(data, segment, 1),
                        p2 = ControlPoint(data, segment, 2), p3 = ControlPoint(data, segment, 3);
  const double duration = WaypointTime(data, segment + 1) - WaypointTime(data, segment);
  const double r = 1.0 - s;
  return (3.0 * (r * r * (p1 - p0) + 2.0 * r * s * (p2 - p1) + s * s * (p3 - p2))).norm() / duration;
}

double SegmentPeakSpeed(const Eigen::VectorXd& data, int segment) {
  constexpr int kSamples = 64;
  int best = 0;
  double best_speed = -1.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double speed = SegmentSpeed(data, segment, static_cast<double>(i) / kSamples);
    if (speed > best_speed) {
      best_speed = speed;
      best = i;
    }
  }
  // Golden-section search on the bracket around the best sample.
  double a = std::max(0.0, (best - 1.0) / kSamples), b = std::min(1.0, (best + 1.0) / kSamples);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  while (b - a > 1e-12) {
    if (SegmentSpeed(data, segment, c) > SegmentSpeed(data, segment, d)) {
      b = d;
    } else {
      a = c;
    }
    c = b - ratio * (b - a);
    d = a + ratio * (b - a);
  }
  return std::max(best_speed, SegmentSpeed(data, segment, 0.5 * (a + b)));
}

}  // namespace

int BezierTrajectory::FlatSize(int num_waypoints) { return 1 + num_waypoints + 8 * (num_waypoints - 1); }

BezierTrajectory BezierTrajectory::ThroughWaypoints(const std::vector<Eigen::Vector2d>& waypoints,
                                                    double peak_speed_m_per_s) {
  const int n = static_cast<int>(waypoints.size());
  if (n < 2) {
    throw std::invalid_argument("BezierTrajectory::ThroughWaypoints: needs at least 2 waypoints, got " +
                                std::to_string(n));
  }
  if (!(peak_speed_m_per_s > 0.0 && std::isfinite(peak_speed_m_per_s))) {
    throw std::invalid_argument("BezierTrajectory::ThroughWaypoints: the peak speed must be > 0 m/s, got " +
                                std::to_string(peak_speed_m_per_s));
  }
  std::vector<double> times(n, 0.0);
  for (int k = 1; k < n; ++k) {
    const double chord = (waypoints[k] - waypoints[k - 1]).norm();
    if (!(chord > 1e-12)) {
      throw std::invalid_argument("BezierTrajectory::ThroughWaypoints: waypoints " + std::to_string(k - 1) + " and " +
                                  std::to_string(k) + " coincide");
    }
    times[k] = times[k - 1] + chord;
  }
  std::vector<Eigen::Vector2d> velocities(n, Eigen::Vector2d::Zero());
  for (int k = 1; k + 1 < n; ++k) {
    velocities[k] = (waypoints[k + 1] - waypoints[k - 1]) / (times[k + 1] - times[k - 1]);
  }
  Eigen::VectorXd data(FlatSize(n));
  data[0] = n;
  for (int k = 0; k < n; ++k) data[1 + k] = times[k];
  for (int s = 0; s + 1 < n; ++s) {
    const double duration = times[s + 1] - times[s];
    const Eigen::Vector2d points[4] = {waypoints[s], waypoints[s] + velocities[s] * duration / 3.0,
                                       waypoints[s + 1] - velocities[s + 1] * duration / 3.0, waypoints[s + 1]};
    for (int k = 0; k < 4; ++k) data.segment<2>(1 + n + 8 * s + 2 * k) = points[k];
  }
  BezierTrajectory trajectory(data);
  const double scale = trajectory.CalcPeakSpeed() / peak_speed_m_per_s;
  trajectory.data_.segment(1, n) *= scale;
  return trajectory;
}

BezierTrajectory BezierTrajectory::FromFlatData(const Eigen::VectorXd& flat_data) {
  const bool sized = flat_data.size() >= 1 && flat_data[0] >= 2.0 && flat_data[0] == std::floor(flat_data[0]) &&
                     flat_data.size() == FlatSize(static_cast<int>(flat_data[0]));
  if (!sized) {
    throw std::invalid_argument("BezierTrajectory::FromFlatData: malformed data of size " +
                                std::to_string(flat_data.size()));
  }
  for (int k = 1; k < static_cast<int>(flat_data[0]); ++k) {
    if (!(flat_data[1 + k] > flat_data[k])) {
      throw std::invalid_argument("BezierTrajectory::FromFlatData: waypoint times must increase");
    }
  }
  return BezierTrajectory(flat_data);
}

int BezierTrajectory::num_waypoints() const { return WaypointCount(data_); }

double BezierTrajectory::duration_s() const { return WaypointTime(data_, num_waypoints() - 1); }

Eigen::Vector2d BezierTrajectory::waypoint(int index) const {
  if (index < 0 || index >= num_waypoints()) {
    throw std::out_of_range("BezierTrajectory::waypoint: index " + std::to_string(index) + " of " +
                            std::to_string(num_waypoints()));
  }
  return index < num_segments() ? ControlPoint(data_, index, 0) : ControlPoint(data_, index - 1, 3);
}

Eigen::Vector2d BezierTrajectory::control_point(int segment, int k) const {
  if (segment < 0 || segment >= num_segments() || k < 0 || k > 3) {
    throw std::out_of_range("BezierTrajectory::control_point: segment " + std::to_string(segment) + ", point " +
                            std::to_string(k));
  }
  return ControlPoint(data_, segment, k);
}

double BezierTrajectory::CalcPeakSpeed() const {
  double peak = 0.0;
  for (int s = 0; s < num_segments(); ++s) peak = std::max(peak, SegmentPeakSpeed(data_, s));
  return peak;
}

TrajectorySample BezierTrajectory::EvaluateFlat(const Eigen::VectorXd& data, double time_s) {
  const int n = WaypointCount(data);
  TrajectorySample sample;
  if (time_s >= WaypointTime(data, n - 1)) {
    sample.pose.head<2>() = ControlPoint(data, n - 2, 3);
    return sample;
  }
  const double t = std::max(time_s, 0.0);
  int segment = 0;
  while (segment + 2 < n && t >= WaypointTime(data, segment + 1)) ++segment;
  const double start = WaypointTime(data, segment);
  const double duration = WaypointTime(data, segment + 1) - start;
  const double s = (t - start) / duration, r = 1.0 - s;
  const Eigen::Vector2d p0 = ControlPoint(data, segment, 0), p1 = ControlPoint(data, segment, 1),
                        p2 = ControlPoint(data, segment, 2), p3 = ControlPoint(data, segment, 3);
  sample.pose.head<2>() = r * r * r * p0 + 3.0 * r * r * s * p1 + 3.0 * r * s * s * p2 + s * s * s * p3;
  sample.velocity.head<2>() = 3.0 * (r * r * (p1 - p0) + 2.0 * r * s * (p2 - p1) + s * s * (p3 - p2)) / duration;
  sample.acceleration.head<2>() = 6.0 * (r * (p2 - 2.0 * p1 + p0) + s * (p3 - 2.0 * p2 + p1)) / (duration * duration);
  return sample;
}

}  // namespace rcdpr::cdpr
