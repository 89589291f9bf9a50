#pragma once

#include <array>

#include <Eigen/Core>

#include "cdpr/model/cdpr_model.h"

namespace rcdpr::optim {

// Weights of the slider objective J(l) = w_kappa kappa(l) + w_lambda lambda(l) (Section IV-B).
struct QualityWeights {
  double kappa = 1.0;
  double lambda = 1.0;
};

// The pose quality at one desired pose as a smooth function of the four slider positions, with
// analytic first and second derivatives, for the slider-prior optimisation:
//  - the unit null vector z = N / |N| of P(x_d, l), N_j = (-1)^j det(P without column j) (eq. 4's
//    z), its Jacobian and the Hessian of each z_j;
//  - det G of the Gram matrix G = A A^T of the translational rows A of P, whose eigenvalues are the
//    squared singular values of eq. (5), with gradient and Hessian; tr G = sum |u_i|^2 = 4 is
//    constant.
// Column i of P depends on slider i only, through the anchor a_i = o_i + l_i d_i, and determinants
// are linear in each column: a derivative replaces the column by its derivative.
class SliderQuality {
 public:
  struct Evaluation {
    Eigen::Vector4d null_vector = Eigen::Vector4d::Zero();
    Eigen::Matrix4d null_vector_jacobian = Eigen::Matrix4d::Zero();  // (j, i) = dz_j / dl_i
    std::array<Eigen::Matrix4d, 4> null_vector_hessians{};           // [j](a, b) = d2 z_j / dl_a dl_b
    double gram_determinant = 0.0;
    double gram_trace = 0.0;
    Eigen::Vector4d gram_determinant_gradient = Eigen::Vector4d::Zero();
    Eigen::Matrix4d gram_determinant_hessian = Eigen::Matrix4d::Zero();
    bool degenerate = true;  // rank(P) < 3 or a cable of zero length: no derivatives
  };

  SliderQuality(const cdpr::CdprModel& model, const Eigen::Vector3d& pose, const QualityWeights& weights);

  // With second derivatives only when `with_hessians`.
  Evaluation Evaluate(const Eigen::Vector4d& sliders_m, bool with_hessians = false) const;
  // J(l) with kappa and lambda exactly as eqs. (4) and (5) define them (non-smooth).
  double Objective(const Eigen::Vector4d& sliders_m) const;
  cdpr::PoseQuality Quality(const Eigen::Vector4d& sliders_m) const;

  const cdpr::CdprModel& model() const { return model_; }
  const Eigen::Vector3d& pose() const { return pose_; }
  const QualityWeights& weights() const { return weights_; }

 private:
  const cdpr::CdprModel& model_;
  Eigen::Vector3d pose_;
  QualityWeights weights_;
};

}  // namespace rcdpr::optim
