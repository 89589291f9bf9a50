#include "cdpr/model/cdpr_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace rcdpr::cdpr {
namespace {

// A cable shorter than this is a platform sitting on its anchor: no direction.
constexpr double kMinimumCableLengthM = 1e-9;

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Matrix2d Rotation(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace

CdprModel::CdprModel(const CdprParameters& parameters) : parameters_(parameters) {
  const auto problems = FindParameterProblems(parameters);
  if (!problems.empty()) {
    std::string message = "CdprModel: invalid parameters:";
    for (const auto& problem : problems) message += "\n  - " + problem.field + ": expected " + problem.expectation;
    throw std::invalid_argument(message);
  }
  for (int i = 0; i < kNumCables; ++i) {
    rail_origins_.col(i) = parameters.cables[i].rail_origin_m;
    rail_directions_.col(i) << std::cos(parameters.cables[i].rail_angle_rad),
        std::sin(parameters.cables[i].rail_angle_rad);
  }
}

Eigen::Vector2d CdprModel::Anchor(int cable, double slider_m) const {
  if (cable < 0 || cable >= kNumCables) {
    throw std::out_of_range("CdprModel::Anchor: cable index must be in [0, 3], got " + std::to_string(cable));
  }
  return rail_origins_.col(cable) + slider_m * rail_directions_.col(cable);
}

Eigen::Matrix<double, 2, kNumCables> CdprModel::Anchors(const Eigen::Vector4d& sliders_m) const {
  return rail_origins_ + rail_directions_ * sliders_m.asDiagonal();
}

CableState CdprModel::CalcCables(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const {
  CableState cables;
  const Eigen::Matrix2d rotation = Rotation(pose[2]);
  const Eigen::Matrix<double, 2, kNumCables> anchors = Anchors(sliders_m);
  for (int i = 0; i < kNumCables; ++i) {
    cables.attachments_m.col(i) = rotation * parameters_.cables[i].attachment_m;
    cables.vectors_m.col(i) = anchors.col(i) - pose.head<2>() - cables.attachments_m.col(i);
    cables.lengths_m[i] = cables.vectors_m.col(i).norm();
    if (cables.lengths_m[i] > kMinimumCableLengthM) {
      cables.directions.col(i) = cables.vectors_m.col(i) / cables.lengths_m[i];
    } else {
      cables.directions.col(i).setZero();
      cables.degenerate = true;
    }
  }
  return cables;
}

Eigen::Vector4d CdprModel::CalcCableLengths(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const {
  return CalcCables(pose, sliders_m).lengths_m;
}

namespace {

// The columns [u_i; r_i x u_i] of the cables' unit directions u_i and attachments r_i.
PullingMap PullingMapOf(const CableState& cables) {
  PullingMap pulling_map;
  for (int i = 0; i < kNumCables; ++i) {
    pulling_map.block<2, 1>(0, i) = cables.directions.col(i);
    pulling_map(2, i) = Cross2(cables.attachments_m.col(i), cables.directions.col(i));
  }
  return pulling_map;
}

}  // namespace

PullingMap CdprModel::CalcPullingMap(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const {
  return PullingMapOf(CalcCables(pose, sliders_m));
}

PoseQuality CdprModel::CalcPoseQuality(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const {
  const CableState cables = CalcCables(pose, sliders_m);
  PoseQuality quality = cdpr::CalcPoseQuality(PullingMapOf(cables));
  if (cables.degenerate) {
    quality.degenerate = true;
    quality.null_vector.setZero();
    quality.kappa = -1.0;
    quality.lambda = -std::abs(quality.lambda);
  }
  return quality;
}

TensionInterval CdprModel::CalcTensionInterval(const PullingMap& pulling_map, const Eigen::Vector3d& wrench) const {
  TensionInterval interval;
  const PoseQuality quality = cdpr::CalcPoseQuality(pulling_map);
  if (quality.degenerate) return interval;
  interval.degenerate = false;
  interval.null_vector = quality.null_vector;
  const Eigen::Matrix3d gram = pulling_map * pulling_map.transpose();
  interval.particular = pulling_map.transpose() * gram.partialPivLu().solve(wrench);
  // tau_min <= p_i + alpha z_i <= tau_max, one linear constraint on alpha per cable.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumCables; ++i) {
    const double p = interval.particular[i], z = interval.null_vector[i];
    const double from_min = parameters_.tension_min_n - p, from_max = parameters_.tension_max_n - p;
    if (z > 0.0) {
      lower = std::max(lower, from_min / z);
      upper = std::min(upper, from_max / z);
    } else if (z < 0.0) {
      lower = std::max(lower, from_max / z);
      upper = std::min(upper, from_min / z);
    } else if (from_min > 0.0 || from_max < 0.0) {
      lower = std::numeric_limits<double>::infinity();  // this cable is fixed outside its limits
    }
  }
  interval.alpha_min = lower;
  interval.alpha_max = upper;
  interval.empty = !(lower <= upper);
  return interval;
}

Eigen::Matrix3d CdprModel::mass_matrix() const {
  return Eigen::Vector3d(parameters_.mass_kg, parameters_.mass_kg, parameters_.inertia_kg_m2).asDiagonal();
}

Eigen::Matrix3d CdprModel::damping_matrix() const {
  return Eigen::Vector3d(parameters_.linear_damping_n_s_per_m, parameters_.linear_damping_n_s_per_m,
                         parameters_.angular_damping_n_m_s_per_rad)
      .asDiagonal();
}

bool CdprModel::PlatformInsideFrame(const Eigen::Vector3d& pose) const {
  if (!pose.allFinite()) return false;
  const double c = std::cos(pose[2]), s = std::sin(pose[2]);
  const double half_width = 0.5 * parameters_.platform_width_m, half_height = 0.5 * parameters_.platform_height_m;
  for (const double bx : {-half_width, half_width}) {
    for (const double by : {-half_height, half_height}) {
      const double x = pose[0] + c * bx - s * by, y = pose[1] + s * bx + c * by;
      if (!(x > 0.0 && x < parameters_.frame_side_m && y > 0.0 && y < parameters_.frame_side_m)) return false;
    }
  }
  return true;
}

bool CdprModel::SlidersWithinTravel(const Eigen::Vector4d& sliders_m) const {
  return sliders_m.allFinite() && (sliders_m.array() >= parameters_.slider_min_m).all() &&
         (sliders_m.array() <= parameters_.slider_max_m).all();
}

}  // namespace rcdpr::cdpr
