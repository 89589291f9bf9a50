#pragma once

#include <Eigen/Core>

#include "cdpr/model/cdpr_parameters.h"
#include "cdpr/model/pose_quality.h"

namespace rcdpr::cdpr {

// The cables at one pose: from each platform attachment to its base anchor.
struct CableState {
  Eigen::Matrix<double, 2, kNumCables> attachments_m;  // R(phi) b_i, relative to the platform centre
  Eigen::Matrix<double, 2, kNumCables> vectors_m;      // a_i - p - R(phi) b_i
  Eigen::Vector4d lengths_m;
  Eigen::Matrix<double, 2, kNumCables> directions;  // unit vectors; zero for a cable of zero length
  bool degenerate = false;                          // some cable has (numerically) zero length
};

// The interval of null-space coordinates alpha for which tau = particular + alpha * null_vector
// lies within [tension_min, tension_max] and produces the wrench (P tau = w).
struct TensionInterval {
  Eigen::Vector4d particular = Eigen::Vector4d::Zero();   // the minimum-norm solution P^+ w
  Eigen::Vector4d null_vector = Eigen::Vector4d::Zero();  // unit, P z = 0
  double alpha_min = 0.0;
  double alpha_max = 0.0;
  bool empty = true;       // no feasible tensions
  bool degenerate = true;  // rank(P) < 3: no 1-D null space, the interval is meaningless
};

// Kinematics and statics of the planar rCDPR (Section III; docs/robot_model.md). Cable i runs from
// body point b_i to anchor a_i(l_s,i) = o_i + l_s,i d_i on its slider rail. The pulling map (wrench
// Jacobian) P has columns [u_i; cross(R b_i, u_i)] with u_i the unit cable direction, so that
// P tau is the wrench [f_x, f_y, m_z] of the tensions on the platform, and P^T = -dL/dx_e.
class CdprModel {
 public:
  // Throws std::invalid_argument listing every problem of `parameters`.
  explicit CdprModel(const CdprParameters& parameters);

  const CdprParameters& parameters() const { return parameters_; }
  Eigen::Vector2d Anchor(int cable, double slider_m) const;
  Eigen::Matrix<double, 2, kNumCables> Anchors(const Eigen::Vector4d& sliders_m) const;
  CableState CalcCables(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const;
  Eigen::Vector4d CalcCableLengths(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const;
  PullingMap CalcPullingMap(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const;
  // kappa and lambda at a pose; degenerate also when a cable has zero length.
  PoseQuality CalcPoseQuality(const Eigen::Vector3d& pose, const Eigen::Vector4d& sliders_m) const;
  // The feasible tensions for wrench `wrench` under the pulling map `pulling_map`, within the
  // tension limits of the parameters.
  TensionInterval CalcTensionInterval(const PullingMap& pulling_map, const Eigen::Vector3d& wrench) const;

  // Whether the whole platform (its b x h rectangle at `pose`) lies strictly inside the frame.
  bool PlatformInsideFrame(const Eigen::Vector3d& pose) const;
  // Whether every slider position lies within the travel [slider_min, slider_max].
  bool SlidersWithinTravel(const Eigen::Vector4d& sliders_m) const;

  // M and D of eq. (2).
  Eigen::Matrix3d mass_matrix() const;
  Eigen::Matrix3d damping_matrix() const;

 private:
  CdprParameters parameters_;
  Eigen::Matrix<double, 2, kNumCables> rail_origins_;
  Eigen::Matrix<double, 2, kNumCables> rail_directions_;
};

}  // namespace rcdpr::cdpr
