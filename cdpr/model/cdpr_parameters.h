#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rcdpr::cdpr {

constexpr int kNumCables = 4;

// One cable: its slider rail (frame {S1}_i: origin and x-axis direction in the world) and the
// point of the platform (body frame) where the cable is attached.
struct CableMount {
  Eigen::Vector2d rail_origin_m;
  double rail_angle_rad;
  Eigen::Vector2d attachment_m;
};

// The physical description of the planar rCDPR of Section III (docs/robot_model.md): geometry,
// mass and damping, and the actuator limits.
struct CdprParameters {
  double frame_side_m = 0.0;  // the square frame [0, side]^2
  std::array<CableMount, kNumCables> cables;
  double slider_min_m = 0.0;  // slider travel l_s,i in [min, max] along each rail
  double slider_max_m = 0.0;
  double platform_width_m = 0.0;
  double platform_height_m = 0.0;
  double mass_kg = 0.0;
  double inertia_kg_m2 = 0.0;
  double linear_damping_n_s_per_m = 0.0;
  double angular_damping_n_m_s_per_rad = 0.0;
  double tension_min_n = 0.0;
  double tension_max_n = 0.0;
  double slider_speed_limit_m_per_s = 0.0;
};

// One problem found in a parameter set: the field (as named in the configuration file, relative
// to the robot section) and what it should have been.
struct ParameterProblem {
  std::string field;
  std::string expectation;
};

// `value` as the robot's configuration errors print it: six significant digits ("0.043", "1e+300").
std::string ParameterText(double value);

// The largest frame side accepted (m): far beyond any cable robot built, small enough that the
// frame's numbers stay ordinary.
constexpr double kMaxFrameSideM = 1000.0;
// How far outside the frame a rail's anchor may reach, as a share of the frame side: a rail mounted
// off the frame's edge (the robustness study's true robots move rails by up to 10 mm).
constexpr double kRailOutsideFrameShare = 0.05;

// Every problem of `parameters`: non-positive mass or inertia, negative damping, tension_min >=
// tension_max or tension_min <= 0, an empty slider range, a non-positive speed limit, a frame side
// outside (0, kMaxFrameSideM], a platform whose diagonal does not fit in the frame, a rail whose
// anchor leaves the frame by more than kRailOutsideFrameShare of its side anywhere on its travel, anchors of two cables
// that coincide anywhere on their travel, coincident attachments.
std::vector<ParameterProblem> FindParameterProblems(const CdprParameters& parameters);

}  // namespace rcdpr::cdpr
