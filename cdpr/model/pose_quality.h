#pragma once

#include <Eigen/Core>

namespace rcdpr::cdpr {

using PullingMap = Eigen::Matrix<double, 3, 4>;

// The pose-quality indices of Section IV, computed from the pulling map P (3 x 4).
struct PoseQuality {
  double kappa = -1.0;                                    // wrench quality, eq. (4); < 0: not wrench feasible
  double lambda = -1.0;                                   // manipulability, eq. (5), signed like kappa
  Eigen::Vector4d null_vector = Eigen::Vector4d::Zero();  // unit z with P z = 0 (zero if degenerate)
  bool degenerate = true;                                 // rank(P) < 3 or a cable of zero length: no 1-D null space
};

// The null space of a rank-3 P (3 x 4) as the generalised cross product of its rows:
// z_j = (-1)^j det(P without column j). P z = 0 exactly in exact arithmetic; z = 0 when rank < 3.
Eigen::Vector4d CalcNullVector(const PullingMap& pulling_map);

// Eq. (4): min|z| / max|z| when all z_i share one strict sign, else its negative. A zero entry
// (the boundary of wrench closure) gives 0; z = 0 (degenerate) gives -1. Invariant to z -> -z.
double CalcWrenchQuality(const Eigen::Vector4d& null_vector);

// Eq. (5): sigma_min / sigma_max of the translational rows of P (the (x, y) part of the twist
// Jacobian P^T), in [0, 1], negated when kappa < 0.
double CalcManipulability(const PullingMap& pulling_map, double kappa);

// kappa and lambda of P together; `degenerate` when the null space is not one-dimensional.
PoseQuality CalcPoseQuality(const PullingMap& pulling_map);

}  // namespace rcdpr::cdpr
