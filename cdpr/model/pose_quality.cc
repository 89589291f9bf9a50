#include "cdpr/model/pose_quality.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace rcdpr::cdpr {
namespace {

// Below this norm of the minors (columns of P have norms of order one) the rank is taken as < 3.
constexpr double kRankTolerance = 1e-12;

}  // namespace

Eigen::Vector4d CalcNullVector(const PullingMap& pulling_map) {
  Eigen::Vector4d z;
  for (int j = 0; j < 4; ++j) {
    Eigen::Matrix3d minor;
    for (int k = 0, column = 0; k < 4; ++k) {
      if (k != j) minor.col(column++) = pulling_map.col(k);
    }
    z[j] = (j % 2 == 0 ? 1.0 : -1.0) * minor.determinant();
  }
  return z;
}

double CalcWrenchQuality(const Eigen::Vector4d& null_vector) {
  const Eigen::Vector4d magnitude = null_vector.cwiseAbs();
  const double largest = magnitude.maxCoeff();
  if (!(largest > 0.0)) return -1.0;
  const double ratio = magnitude.minCoeff() / largest;
  const bool all_positive = (null_vector.array() > 0.0).all();
  const bool all_negative = (null_vector.array() < 0.0).all();
  if (all_positive || all_negative) return ratio;
  return ratio == 0.0 ? 0.0 : -ratio;
}

double CalcManipulability(const PullingMap& pulling_map, double kappa) {
  // Singular values of the 2 x 4 block A are the square roots of the eigenvalues of A A^T.
  const Eigen::Matrix<double, 2, 4> translational = pulling_map.topRows<2>();
  const Eigen::Matrix2d gram = translational * translational.transpose();
  const double half_trace = 0.5 * gram.trace();
  const double spread =
      std::sqrt(std::max(0.0, 0.25 * (gram(0, 0) - gram(1, 1)) * (gram(0, 0) - gram(1, 1)) + gram(0, 1) * gram(0, 1)));
  const double largest = half_trace + spread;
  const double smallest = std::max(0.0, half_trace - spread);
  const double lambda = largest > 0.0 ? std::sqrt(smallest / largest) : 0.0;
  return kappa < 0.0 ? -lambda : lambda;
}

PoseQuality CalcPoseQuality(const PullingMap& pulling_map) {
  PoseQuality quality;
  const Eigen::Vector4d z = CalcNullVector(pulling_map);
  const double norm = z.norm();
  quality.degenerate = !(norm > kRankTolerance);
  quality.null_vector = quality.degenerate ? Eigen::Vector4d::Zero() : Eigen::Vector4d(z / norm);
  quality.kappa = CalcWrenchQuality(quality.null_vector);
  quality.lambda = CalcManipulability(pulling_map, quality.kappa);
  return quality;
}

}  // namespace rcdpr::cdpr
