#include "optim/warm_interior_point.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace rcdpr::optim {
namespace {

constexpr int kN = SliderPriorProblem::kNumVariables;
constexpr int kG = SliderPriorProblem::kNumConstraints;
constexpr int kM = kG + 2 * kN;  // the constraints, then the lower and the upper bounds
using VectorN = Eigen::Matrix<double, kN, 1>;
using VectorM = Eigen::Matrix<double, kM, 1>;
using MatrixMN = Eigen::Matrix<double, kM, kN>;
using MatrixN = Eigen::Matrix<double, kN, kN>;

// Ipopt's warm start: a small initial barrier, points and multipliers pushed this far inside.
constexpr double kInitialBarrier = 1e-6;
constexpr double kPush = 1e-9;
// Ipopt's bound_relax_factor: bounds and constraints relaxed by this (times max(1, |bound|)), the
// solution then projected into the original bounds (honor_original_bounds), so that a variable at
// its bound ends exactly there, as Ipopt's do.
constexpr double kRelax = 1e-8;
double Relaxation(double bound) { return kRelax * std::max(1.0, std::abs(bound)); }
// Ipopt's scaling of the dual infeasibility and complementarity by the size of the multipliers.
constexpr double kMultiplierScale = 100.0;
// Ipopt's "acceptable" level (acceptable_tol): a point this close to optimal is taken when the
// method cannot make progress any more, as Ipopt's Solved_To_Acceptable_Level is.
constexpr double kAcceptableError = 1e-6;

// Everything about the problem at one x.
struct Point {
  VectorN x;
  double f = 0.0;
  VectorN gradient;
  VectorM c;  // c(x) >= 0
  MatrixMN jacobian;
};

class Evaluator {
 public:
  explicit Evaluator(SliderPriorProblem* problem) : problem_(problem) {
    Ipopt::Number x_l[kN], x_u[kN], g_l[kG], g_u[kG];
    problem_->get_bounds_info(kN, x_l, x_u, kG, g_l, g_u);
    lower_ = Eigen::Map<const VectorN>(x_l);
    upper_ = Eigen::Map<const VectorN>(x_u);
    for (int i = 0; i < kN; ++i) {
      relaxed_lower_[i] = lower_[i] - Relaxation(lower_[i]);
      relaxed_upper_[i] = upper_[i] + Relaxation(upper_[i]);
    }
    for (int i = 0; i < kG; ++i) relaxed_g_[i] = Relaxation(g_l[i]);
  }

  // x projected into the original bounds.
  VectorN Project(const VectorN& x) const { return x.cwiseMax(lower_).cwiseMin(upper_); }

  // False when the problem cannot be evaluated at x (a degenerate pose quality).
  bool Evaluate(const VectorN& x, Point* point) const {
    point->x = x;
    Ipopt::Number g[kG], jacobian[kG * kN], gradient[kN];
    if (!problem_->eval_f(kN, x.data(), true, point->f) || !problem_->eval_grad_f(kN, x.data(), false, gradient) ||
        !problem_->eval_g(kN, x.data(), false, kG, g) ||
        !problem_->eval_jac_g(kN, x.data(), false, kG, kG * kN, nullptr, nullptr, jacobian)) {
      return false;
    }
    point->gradient = Eigen::Map<const VectorN>(gradient);
    point->c.head<kG>() = Eigen::Map<const Eigen::Matrix<double, kG, 1>>(g) + relaxed_g_;
    point->c.segment<kN>(kG) = x - relaxed_lower_;
    point->c.tail<kN>() = relaxed_upper_ - x;
    point->jacobian.topRows<kG>() = Eigen::Map<const Eigen::Matrix<double, kG, kN, Eigen::RowMajor>>(jacobian);
    point->jacobian.middleRows<kN>(kG) = MatrixN::Identity();
    point->jacobian.bottomRows<kN>() = -MatrixN::Identity();
    return point->x.allFinite() && point->c.allFinite() && point->jacobian.allFinite();
  }

  // The Hessian of f - y^T c (the bounds are linear; the problem's Lagrangian is f + lambda^T g).
  bool Hessian(const Point& point, const VectorM& y, MatrixN* hessian) const {
    Ipopt::Number lambda[kG], values[kN * (kN + 1) / 2];
    for (int i = 0; i < kG; ++i) lambda[i] = -y[i];
    if (!problem_->eval_h(kN, point.x.data(), false, 1.0, kG, lambda, true, kN * (kN + 1) / 2, nullptr, nullptr,
                          values)) {
      return false;
    }
    for (int r = 0, e = 0; r < kN; ++r) {
      for (int c = 0; c <= r; ++c, ++e) (*hessian)(r, c) = (*hessian)(c, r) = values[e];
    }
    return hessian->allFinite();
  }

 private:
  SliderPriorProblem* problem_;
  VectorN lower_, upper_, relaxed_lower_, relaxed_upper_;
  Eigen::Matrix<double, kG, 1> relaxed_g_;
};

double Merit(const Point& point, const VectorM& s, double mu, double nu) {
  return point.f - mu * s.array().log().sum() + nu * (point.c - s).lpNorm<1>();
}

// The largest step in (0, 1] that keeps v + step dv >= (1 - tau) v.
double FractionToBoundary(const VectorM& v, const VectorM& dv, double tau) {
  double step = 1.0;
  for (int j = 0; j < kM; ++j) {
    if (dv[j] < 0.0) step = std::min(step, -tau * v[j] / dv[j]);
  }
  return step;
}

}  // namespace

WarmInteriorPoint::WarmInteriorPoint(double tolerance, int max_iterations)
    : tolerance_(tolerance), max_iterations_(max_iterations) {}

WarmInteriorPoint::Result WarmInteriorPoint::Solve(SliderPriorProblem* problem,
                                                   const SliderPriorProblem::Multipliers& start) const {
  Result result;
  const Evaluator evaluator(problem);
  Point point;
  Ipopt::Number x0[kN];
  problem->get_starting_point(kN, true, x0, false, nullptr, nullptr, kG, false, nullptr);
  if (!evaluator.Evaluate(Eigen::Map<const VectorN>(x0), &point)) {
    result.status = "cannot evaluate the start";
    return result;
  }
  VectorM s = point.c.cwiseMax(kPush);
  VectorM y;
  y.head<kG>() = -start.constraints;
  y.segment<kN>(kG) = start.lower;
  y.tail<kN>() = start.upper;
  y = y.cwiseMax(kPush);
  // A start at an optimum (small complementarity) keeps a barrier as small as it is.
  double mu = std::clamp(s.dot(y) / kM, tolerance_ / 10.0, kInitialBarrier);
  MatrixN hessian;
  // The point at the start of an iteration, and its KKT error, for an acceptable end.
  double error = 0.0;
  const auto stop = [&](const char* why) {
    result.converged = error <= kAcceptableError;
    result.status = result.converged ? std::string("solved to an acceptable level (") + why + ")" : why;
  };
  for (result.iterations = 0; result.iterations <= max_iterations_; ++result.iterations) {
    const VectorN dual = point.gradient - point.jacobian.transpose() * y;
    const VectorM primal = point.c - s;
    const double scale = std::max(kMultiplierScale, y.lpNorm<1>() / kM) / kMultiplierScale;
    error = std::max({dual.lpNorm<Eigen::Infinity>() / scale, primal.lpNorm<Eigen::Infinity>(),
                      s.cwiseProduct(y).lpNorm<Eigen::Infinity>() / scale});
    if (error <= tolerance_) {
      result.converged = true;
      result.status = "converged";
      break;
    }
    if (result.iterations == max_iterations_) {
      stop("too many iterations");
      break;
    }
    // Ipopt's monotone rule: the barrier parameter falls, repeatedly, while its problem is solved.
    const auto barrier_error = [&] {
      return std::max({dual.lpNorm<Eigen::Infinity>() / scale, primal.lpNorm<Eigen::Infinity>(),
                       (s.cwiseProduct(y).array() - mu).abs().maxCoeff() / scale});
    };
    while (mu > tolerance_ / 10.0 && barrier_error() <= 10.0 * mu) {
      mu = std::max(tolerance_ / 10.0, std::min(mu / 5.0, std::pow(mu, 1.5)));
    }

    // The Newton step of the perturbed KKT conditions, reduced to dx.
    if (!evaluator.Hessian(point, y, &hessian)) {
      stop("cannot evaluate the Hessian");
      break;
    }
    const VectorM sigma = y.cwiseQuotient(s);
    const VectorM complementarity = s.cwiseProduct(y).array() - mu;
    const MatrixN reduced = hessian + point.jacobian.transpose() * sigma.asDiagonal() * point.jacobian;
    const VectorN rhs =
        -dual - point.jacobian.transpose() * (complementarity + y.cwiseProduct(primal)).cwiseQuotient(s);
    Eigen::LLT<MatrixN> factor;
    double regularisation = 0.0;
    factor.compute(reduced);
    while (factor.info() != Eigen::Success) {
      regularisation = regularisation == 0.0 ? 1e-8 : 10.0 * regularisation;
      if (regularisation > 1e6) break;
      factor.compute(reduced + regularisation * MatrixN::Identity());
    }
    if (factor.info() != Eigen::Success) {
      stop("the reduced Newton matrix cannot be made positive definite");
      break;
    }
    const VectorN dx = factor.solve(rhs);
    const VectorM ds = point.jacobian * dx + primal;
    const VectorM dy = -(complementarity + y.cwiseProduct(ds)).cwiseQuotient(s);

    const double tau = std::max(0.99, 1.0 - mu);
    const double step_primal = FractionToBoundary(s, ds, tau);
    const double step_dual = FractionToBoundary(y, dy, tau);
    // Backtracking on the merit, with a penalty that makes the step a descent direction.
    const double nu = std::max(1.0, 2.0 * (y + dy).lpNorm<Eigen::Infinity>());
    const double merit = Merit(point, s, mu, nu);
    const double slope = point.gradient.dot(dx) - mu * ds.cwiseQuotient(s).sum() - nu * primal.lpNorm<1>();
    double step = step_primal;
    Point trial;
    bool accepted = false;
    for (int halving = 0; halving < 30; ++halving) {
      const VectorM trial_s = s + step * ds;
      if (evaluator.Evaluate(point.x + step * dx, &trial) &&
          Merit(trial, trial_s, mu, nu) <= merit + 1e-4 * step * std::min(slope, 0.0)) {
        s = trial_s;
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) {
      stop("the line search failed");
      break;
    }
    point = trial;
    y += step_dual * dy;
  }
  if (!result.converged) return result;
  result.x = evaluator.Project(point.x);
  result.multipliers.constraints = -y.head<kG>();
  result.multipliers.lower = y.segment<kN>(kG);
  result.multipliers.upper = y.tail<kN>();
  return result;
}

}  // namespace rcdpr::optim
