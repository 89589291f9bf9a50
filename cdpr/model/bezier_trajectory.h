#pragma once

#include <vector>

#include <Eigen/Core>

namespace rcdpr::cdpr {

// A desired platform state at one time: pose [x, y, phi] and its first two derivatives.
struct TrajectorySample {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

// The reference trajectories of Section V-A: a piecewise cubic Bezier curve through waypoints in
// the plane (phi_d = 0), C1-continuous in time, at rest at both ends, and time-scaled so that its
// peak speed equals a given limit. Construction: waypoint times from chord lengths, Catmull-Rom
// velocities at interior waypoints (zero at the ends), Hermite-to-Bezier control points per
// segment; scaling all times by a common factor leaves the path and scales every speed, which sets
// the peak exactly. After the end it holds the last waypoint at rest.
//
// The whole curve is stored in one flat vector (see flat_data), which EvaluateFlat reads without
// allocating.
class BezierTrajectory {
 public:
  // Throws std::invalid_argument for fewer than 2 waypoints, coincident consecutive waypoints or a
  // non-positive speed.
  static BezierTrajectory ThroughWaypoints(const std::vector<Eigen::Vector2d>& waypoints, double peak_speed_m_per_s);
  // Wraps data made by flat_data(); throws std::invalid_argument when it is malformed.
  static BezierTrajectory FromFlatData(const Eigen::VectorXd& flat_data);
  // Size of flat_data() for `num_waypoints` waypoints.
  static int FlatSize(int num_waypoints);
  // Evaluates flat data directly, without allocating.
  static TrajectorySample EvaluateFlat(const Eigen::VectorXd& flat_data, double time_s);

  int num_waypoints() const;
  int num_segments() const { return num_waypoints() - 1; }
  double duration_s() const;
  Eigen::Vector2d waypoint(int index) const;
  // Control point k (0..3) of segment `segment`.
  Eigen::Vector2d control_point(int segment, int k) const;
  const Eigen::VectorXd& flat_data() const { return data_; }

  TrajectorySample Evaluate(double time_s) const { return EvaluateFlat(data_, time_s); }
  // The largest speed along the curve, searched numerically (dense sampling refined by golden
  // section on every segment).
  double CalcPeakSpeed() const;

 private:
  explicit BezierTrajectory(Eigen::VectorXd data) : data_(std::move(data)) {}

  // Layout: [N, t_0 .. t_{N-1}, then per segment 4 control points (x, y)].
  Eigen::VectorXd data_;
};

}  // namespace rcdpr::cdpr
