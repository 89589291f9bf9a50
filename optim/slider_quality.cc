#include "optim/slider_quality.h"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace rcdpr::optim {
namespace {

constexpr double kRankTolerance = 1e-12;

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

SliderQuality::SliderQuality(const cdpr::CdprModel& model, const Eigen::Vector3d& pose, const QualityWeights& weights)
    : model_(model), pose_(pose), weights_(weights) {}

cdpr::PoseQuality SliderQuality::Quality(const Eigen::Vector4d& sliders_m) const {
  return model_.CalcPoseQuality(pose_, sliders_m);
}

double SliderQuality::Objective(const Eigen::Vector4d& sliders_m) const {
  const cdpr::PoseQuality quality = Quality(sliders_m);
  return weights_.kappa * quality.kappa + weights_.lambda * quality.lambda;
}

SliderQuality::Evaluation SliderQuality::Evaluate(const Eigen::Vector4d& sliders_m, bool with_hessians) const {
  Evaluation result;
  const cdpr::CableState cables = model_.CalcCables(pose_, sliders_m);
  if (cables.degenerate) return result;
  const cdpr::PullingMap p = model_.CalcPullingMap(pose_, sliders_m);

  // Column derivatives. The anchor moves along the rail direction d, so the cable vector c moves by
  // d, its length by L' = u.d, and the unit vector u = c / L by u' = (d - u (u.d)) / L and
  // u'' = -(2 u' (u.d) + u (u'.d)) / L; the moment row is cross(R b, u).
  cdpr::PullingMap dp, ddp;
  Eigen::Matrix<double, 2, 4> du, ddu;
  for (int i = 0; i < 4; ++i) {
    const double angle = model_.parameters().cables[i].rail_angle_rad;
    const Eigen::Vector2d rail(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d u = cables.directions.col(i);
    const double length = cables.lengths_m[i];
    du.col(i) = (rail - u * u.dot(rail)) / length;
    ddu.col(i) = -(2.0 * du.col(i) * u.dot(rail) + u * du.col(i).dot(rail)) / length;
    const Eigen::Vector2d arm = cables.attachments_m.col(i);
    dp.block<2, 1>(0, i) = du.col(i);
    dp(2, i) = Cross2(arm, du.col(i));
    ddp.block<2, 1>(0, i) = ddu.col(i);
    ddp(2, i) = Cross2(arm, ddu.col(i));
  }

  // N_j = (-1)^j det(P without column j) and its derivatives by column substitution.
  Eigen::Vector4d n;
  Eigen::Matrix4d dn = Eigen::Matrix4d::Zero();
  std::array<Eigen::Matrix4d, 4> ddn;
  for (int j = 0; j < 4; ++j) {
    ddn[j].setZero();
    const double sign = j % 2 == 0 ? 1.0 : -1.0;
    auto minor = [&](int a, const cdpr::PullingMap& a_columns, int b, const cdpr::PullingMap& b_columns) {
      Eigen::Matrix3d m;
      for (int k = 0, c = 0; k < 4; ++k) {
        if (k == j) continue;
        m.col(c++) = k == a ? a_columns.col(k) : (k == b ? b_columns.col(k) : p.col(k));
      }
      return sign * m.determinant();
    };
    n[j] = minor(-1, p, -1, p);
    for (int a = 0; a < 4; ++a) {
      if (a == j) continue;
      dn(j, a) = minor(a, dp, -1, p);
      if (!with_hessians) continue;
      ddn[j](a, a) = minor(a, ddp, -1, p);
      for (int b = a + 1; b < 4; ++b) {
        if (b == j) continue;
        ddn[j](a, b) = ddn[j](b, a) = minor(a, dp, b, dp);
      }
    }
  }
  const double norm = n.norm();
  if (!(norm > kRankTolerance)) return result;
  result.degenerate = false;
  const Eigen::Vector4d z = n / norm;
  result.null_vector = z;
  // z = N / rho, rho = |N|: dz = (dN - z (z.dN)) / rho.
  const Eigen::Matrix4d projector = Eigen::Matrix4d::Identity() - z * z.transpose();
  result.null_vector_jacobian = projector * dn / norm;

  const Eigen::Matrix<double, 2, 4> a = p.topRows<2>();
  const Eigen::Matrix2d gram = a * a.transpose();
  result.gram_determinant = gram.determinant();
  result.gram_trace = gram.trace();
  // For 2 x 2 matrices, d det = B(G, dG) and d2 det = B(dG_a, dG_b) + B(G, d2G_ab), with the
  // symmetric bilinear form B(X, Y) = X00 Y11 + X11 Y00 - X01 Y10 - X10 Y01.
  auto bilinear = [](const Eigen::Matrix2d& x, const Eigen::Matrix2d& y) {
    return x(0, 0) * y(1, 1) + x(1, 1) * y(0, 0) - x(0, 1) * y(1, 0) - x(1, 0) * y(0, 1);
  };
  std::array<Eigen::Matrix2d, 4> dgram;
  for (int i = 0; i < 4; ++i) {
    dgram[i] = du.col(i) * a.col(i).transpose() + a.col(i) * du.col(i).transpose();
    result.gram_determinant_gradient[i] = bilinear(gram, dgram[i]);
  }
  if (!with_hessians) return result;

  // d2z_ab = [d2N_ab - dz_b (z.dN_a) - z (dz_b.dN_a + z.d2N_ab)] / rho - (dN_a - z (z.dN_a)) (z.dN_b) / rho^2
  const Eigen::Matrix4d& dz = result.null_vector_jacobian;
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 4; ++y) {
      Eigen::Vector4d second;
      for (int j = 0; j < 4; ++j) second[j] = ddn[j](x, y);
      const Eigen::Vector4d dn_x = dn.col(x), dn_y = dn.col(y);
      const Eigen::Vector4d value =
          (second - dz.col(y) * z.dot(dn_x) - z * (dz.col(y).dot(dn_x) + z.dot(second))) / norm -
          (dn_x - z * z.dot(dn_x)) * z.dot(dn_y) / (norm * norm);
      for (int j = 0; j < 4; ++j) result.null_vector_hessians[j](x, y) = value[j];
    }
  }
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 4; ++y) {
      Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
      if (x == y) {
        const Eigen::Vector2d u = a.col(x);
        second = ddu.col(x) * u.transpose() + 2.0 * du.col(x) * du.col(x).transpose() + u * ddu.col(x).transpose();
      }
      result.gram_determinant_hessian(x, y) = bilinear(dgram[x], dgram[y]) + bilinear(gram, second);
    }
  }
  return result;
}

}  // namespace rcdpr::optim
