#include "optim/slider_prior_problem.h"

#include <algorithm>
#include <cmath>

namespace rcdpr::optim {
namespace {

constexpr double kInfinity = 2e19;  // Ipopt's default "no bound" threshold is 1e19
constexpr double kMinimumUpperBound = 1e-6;

}  // namespace

SliderPriorProblem::SliderPriorProblem(const SliderQuality& quality, const Eigen::Vector4d& start,
                                       double kappa_lower_bound) {
  Reset(quality, start, kappa_lower_bound);
}

void SliderPriorProblem::Reset(const SliderQuality& quality, const Eigen::Vector4d& start, double kappa_lower_bound) {
  quality_ = &quality;
  start_ = start;
  kappa_lower_bound_ = kappa_lower_bound;
  evaluated_sliders_.setConstant(-1e300);
  const SliderQuality::Evaluation at_start = quality.Evaluate(start);
  orientation_ = at_start.null_vector.sum() < 0.0 ? -1.0 : 1.0;
  solution_ = InitialVariables(start);
  status_ = Ipopt::UNASSIGNED;
}

Eigen::Matrix<double, SliderPriorProblem::kNumVariables, 1> SliderPriorProblem::InitialVariables(
    const Eigen::Vector4d& sliders) const {
  const SliderQuality::Evaluation e = quality_->Evaluate(sliders);
  const Eigen::Vector4d z = orientation_ * e.null_vector;
  Eigen::Matrix<double, kNumVariables, 1> x;
  x.head<4>() = sliders;
  x[4] = z.minCoeff();
  x[5] = std::max(z.maxCoeff(), kMinimumUpperBound);
  x[6] = std::clamp(x[4] / x[5], std::max(-1.0, kappa_lower_bound_), 1.0);
  const double half_trace = 0.5 * e.gram_trace;
  const double spread = std::sqrt(std::max(0.0, half_trace * half_trace - e.gram_determinant));
  x[7] = half_trace + spread > 0.0 ? std::sqrt(std::max(0.0, half_trace - spread) / (half_trace + spread)) : 0.0;
  return x;
}

bool SliderPriorProblem::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                      Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = kNumVariables;
  m = kNumConstraints;
  nnz_jac_g = kNumVariables * kNumConstraints;          // dense: the problem is tiny
  nnz_h_lag = kNumVariables * (kNumVariables + 1) / 2;  // dense lower triangle
  index_style = C_STYLE;
  return true;
}

bool SliderPriorProblem::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                         Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const auto& robot = quality_->model().parameters();
  for (int i = 0; i < 4; ++i) {
    x_l[i] = robot.slider_min_m;
    x_u[i] = robot.slider_max_m;
  }
  x_l[4] = -1.0;  // t: |z_i| <= 1
  x_u[4] = 1.0;
  x_l[5] = kMinimumUpperBound;  // u
  x_u[5] = 1.0;
  x_l[6] = std::max(-1.0, kappa_lower_bound_);  // k
  x_u[6] = 1.0;
  x_l[7] = 0.0;  // v
  x_u[7] = 1.0;
  for (Ipopt::Index c = 0; c < m; ++c) {
    g_l[c] = 0.0;
    g_u[c] = kInfinity;
  }
  return true;
}

bool SliderPriorProblem::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                            Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index, bool init_lambda,
                                            Ipopt::Number* lambda) {
  if (init_x) {
    const Eigen::Matrix<double, kNumVariables, 1> start = InitialVariables(start_);
    std::copy(start.data(), start.data() + kNumVariables, x);
  }
  if (init_z) {
    std::copy(start_multipliers_.lower.data(), start_multipliers_.lower.data() + kNumVariables, z_l);
    std::copy(start_multipliers_.upper.data(), start_multipliers_.upper.data() + kNumVariables, z_u);
  }
  if (init_lambda) {
    std::copy(start_multipliers_.constraints.data(), start_multipliers_.constraints.data() + kNumConstraints, lambda);
  }
  return true;
}

bool SliderPriorProblem::Update(const Ipopt::Number* x) {
  const Eigen::Map<const Eigen::Vector4d> sliders(x);
  if (sliders != evaluated_sliders_) {
    evaluation_ = quality_->Evaluate(sliders, true);
    evaluated_sliders_ = sliders;
  }
  return !evaluation_.degenerate;
}

bool SliderPriorProblem::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& objective) {
  objective = -(quality_->weights().kappa * x[6] + quality_->weights().lambda * x[7]);
  return true;
}

bool SliderPriorProblem::eval_grad_f(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number* gradient) {
  std::fill(gradient, gradient + kNumVariables, 0.0);
  gradient[6] = -quality_->weights().kappa;
  gradient[7] = -quality_->weights().lambda;
  return true;
}

bool SliderPriorProblem::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  if (!Update(x)) return false;
  const Eigen::Vector4d z = orientation_ * evaluation_.null_vector;
  const double t = x[4], u = x[5], k = x[6], v = x[7];
  for (int i = 0; i < 4; ++i) {
    g[i] = z[i] - t;
    g[4 + i] = u - z[i];
  }
  g[8] = t - k * u;
  const double w = 1.0 + v * v;
  g[9] = evaluation_.gram_determinant * w * w - v * v * evaluation_.gram_trace * evaluation_.gram_trace;
  return true;
}

bool SliderPriorProblem::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                                    Ipopt::Index* rows, Ipopt::Index* columns, Ipopt::Number* values) {
  if (values == nullptr) {
    for (int c = 0; c < kNumConstraints; ++c) {
      for (int j = 0; j < kNumVariables; ++j) {
        rows[c * kNumVariables + j] = c;
        columns[c * kNumVariables + j] = j;
      }
    }
    return true;
  }
  if (!Update(x)) return false;
  Eigen::Map<Eigen::Matrix<double, kNumConstraints, kNumVariables, Eigen::RowMajor>> jacobian(values);
  jacobian.setZero();
  const Eigen::Matrix4d dz = orientation_ * evaluation_.null_vector_jacobian;
  const double u = x[5], k = x[6], v = x[7];
  jacobian.block<4, 4>(0, 0) = dz;
  jacobian.block<4, 1>(0, 4).setConstant(-1.0);
  jacobian.block<4, 4>(4, 0) = -dz;
  jacobian.block<4, 1>(4, 5).setConstant(1.0);
  jacobian(8, 4) = 1.0;
  jacobian(8, 5) = -k;
  jacobian(8, 6) = -u;
  // tr G = sum |u_i|^2 = 4 does not depend on the sliders.
  const double w = 1.0 + v * v, trace = evaluation_.gram_trace;
  jacobian.block<1, 4>(9, 0) = w * w * evaluation_.gram_determinant_gradient.transpose();
  jacobian(9, 7) = evaluation_.gram_determinant * 4.0 * v * w - 2.0 * v * trace * trace;
  return true;
}

bool SliderPriorProblem::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number, Ipopt::Index,
                                const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows,
                                Ipopt::Index* columns, Ipopt::Number* values) {
  if (values == nullptr) {
    for (int r = 0, e = 0; r < kNumVariables; ++r) {
      for (int c = 0; c <= r; ++c, ++e) {
        rows[e] = r;
        columns[e] = c;
      }
    }
    return true;
  }
  // The objective is linear; the Lagrangian's curvature is that of the constraints.
  if (!Update(x)) return false;
  Eigen::Matrix<double, kNumVariables, kNumVariables> h = Eigen::Matrix<double, kNumVariables, kNumVariables>::Zero();
  Eigen::Matrix4d sliders = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) {
    sliders += orientation_ * (lambda[i] - lambda[4 + i]) * evaluation_.null_vector_hessians[i];
  }
  const double v = x[7], w = 1.0 + v * v, trace = evaluation_.gram_trace;
  sliders += lambda[9] * w * w * evaluation_.gram_determinant_hessian;
  h.topLeftCorner<4, 4>() = sliders;
  h(6, 5) = h(5, 6) = -lambda[8];  // t - k u
  h.block<1, 4>(7, 0) = lambda[9] * 4.0 * v * w * evaluation_.gram_determinant_gradient.transpose();
  h(7, 7) = lambda[9] * (evaluation_.gram_determinant * (4.0 * w + 8.0 * v * v) - 2.0 * trace * trace);
  for (int r = 0, e = 0; r < kNumVariables; ++r) {
    for (int c = 0; c <= r; ++c, ++e) values[e] = h(r, c);
  }
  return true;
}

void SliderPriorProblem::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x,
                                           const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index,
                                           const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                                           const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solution_ = Eigen::Map<const Eigen::Matrix<double, kNumVariables, 1>>(x);
  multipliers_.lower = Eigen::Map<const Eigen::Matrix<double, kNumVariables, 1>>(z_l);
  multipliers_.upper = Eigen::Map<const Eigen::Matrix<double, kNumVariables, 1>>(z_u);
  multipliers_.constraints = Eigen::Map<const Eigen::Matrix<double, kNumConstraints, 1>>(lambda);
}

}  // namespace rcdpr::optim
