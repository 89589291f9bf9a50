#include "cdpr/model/cdpr_parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace rcdpr::cdpr {
namespace {

// Shortest distance between segments [p0, p1] and [q0, q1] in the plane.
double SegmentDistance(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                       const Eigen::Vector2d& q1) {
  auto point_to_segment = [](const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double length_squared = ab.squaredNorm();
    const double s = length_squared > 0.0 ? std::clamp((x - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
    return (a + s * ab - x).norm();
  };
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Eigen::Vector2d r = p1 - p0, s = q1 - q0;
  const double denominator = cross(r, s);
  if (std::abs(denominator) > 1e-15) {
    const double t = cross(q0 - p0, s) / denominator, u = cross(q0 - p0, r) / denominator;
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) return 0.0;  // they cross
  }
  return std::min({point_to_segment(p0, q0, q1), point_to_segment(p1, q0, q1), point_to_segment(q0, p0, p1),
                   point_to_segment(q1, p0, p1)});
}

}  // namespace

std::string ParameterText(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::vector<ParameterProblem> FindParameterProblems(const CdprParameters& p) {
  std::vector<ParameterProblem> problems;
  auto require = [&problems](bool ok, const std::string& field, const std::string& expectation) {
    if (!ok) problems.push_back({field, expectation});
  };
  require(p.frame_side_m > 0.0 && p.frame_side_m <= kMaxFrameSideM, "frame_side_m",
          "a frame side in (0, " + ParameterText(kMaxFrameSideM) + "] m");
  require(p.mass_kg > 0.0, "mass_kg", "a mass > 0 kg");
  require(p.inertia_kg_m2 > 0.0, "inertia_kg_m2", "an inertia > 0 kg m^2");
  require(p.linear_damping_n_s_per_m >= 0.0, "linear_damping_n_s_per_m", "a damping >= 0 N s/m");
  require(p.angular_damping_n_m_s_per_rad >= 0.0, "angular_damping_n_m_s_per_rad", "a damping >= 0 N m s/rad");
  require(p.tension_min_n > 0.0, "tension_min_n", "a minimum tension > 0 N (cables cannot push)");
  require(p.tension_min_n < p.tension_max_n, "tension_max_n", "a maximum tension above tension_min_n");
  require(p.slider_min_m <= p.slider_max_m, "slider_travel_m", "a travel [min, max] with min <= max");
  require(p.slider_speed_limit_m_per_s > 0.0, "slider_speed_limit_m_per_s", "a speed limit > 0 m/s");
  require(p.platform_width_m > 0.0, "platform_width_m", "a width > 0 m");
  require(p.platform_height_m > 0.0, "platform_height_m", "a height > 0 m");
  const double diagonal_m = std::hypot(p.platform_width_m, p.platform_height_m);
  require(!(diagonal_m >= p.frame_side_m), "platform_width_m",
          "a platform that fits in the frame (diagonal " + ParameterText(diagonal_m) + " m, frame side " +
              ParameterText(p.frame_side_m) + " m)");
  constexpr double kCoincidenceM = 1e-9;
  for (int i = 0; i < kNumCables; ++i) {
    const CableMount& a = p.cables[i];
    const Eigen::Vector2d da(std::cos(a.rail_angle_rad), std::sin(a.rail_angle_rad));
    const double reach_m = kRailOutsideFrameShare * p.frame_side_m;
    for (const double travel_m : {p.slider_min_m, p.slider_max_m}) {
      const Eigen::Vector2d anchor = a.rail_origin_m + travel_m * da;
      const bool on_frame = anchor.x() >= -reach_m && anchor.x() <= p.frame_side_m + reach_m &&
                            anchor.y() >= -reach_m && anchor.y() <= p.frame_side_m + reach_m;
      require(on_frame, "cables",
              "rails on the frame [0, " + ParameterText(p.frame_side_m) + "]^2 (at most " + ParameterText(reach_m) +
                  " m outside it) over the slider travel, but cable " + std::to_string(i) + "'s anchor is at (" +
                  ParameterText(anchor.x()) + ", " + ParameterText(anchor.y()) + ") m at travel " +
                  ParameterText(travel_m) + " m");
    }
    for (int j = i + 1; j < kNumCables; ++j) {
      const CableMount& b = p.cables[j];
      const Eigen::Vector2d db(std::cos(b.rail_angle_rad), std::sin(b.rail_angle_rad));
      const double distance =
          SegmentDistance(a.rail_origin_m + p.slider_min_m * da, a.rail_origin_m + p.slider_max_m * da,
                          b.rail_origin_m + p.slider_min_m * db, b.rail_origin_m + p.slider_max_m * db);
      require(distance > kCoincidenceM, "cables",
              "anchors that never coincide, but the rails of cables " + std::to_string(i) + " and " +
                  std::to_string(j) + " meet");
      require(
          (a.attachment_m - b.attachment_m).norm() > kCoincidenceM, "cables",
          "distinct attachment points, but cables " + std::to_string(i) + " and " + std::to_string(j) + " share one");
    }
  }
  return problems;
}

}  // namespace rcdpr::cdpr
