#pragma once

#include <string>

#include <Eigen/Core>

#include "optim/slider_prior_problem.h"

namespace rcdpr::optim {

// A primal-dual interior-point method for the slider-prior NLP (SliderPriorProblem) from a start
// next to its solution: the previous prior along a reference, with that solution's multipliers.
// It solves the same problem as Ipopt does (the same variables, constraints, bounds and exact
// derivatives, through the problem's TNLP functions) without Ipopt's per-solve set-up, timing
// system calls and MUMPS, for the warm solves that make up nearly all prior solves; the solver
// falls back to Ipopt whenever it does not converge.
//
// Formulation: every constraint g_i(x) >= 0 and every bound (x - x_l >= 0, x_u - x >= 0) is one
// inequality c_j(x) >= 0 with slack s_j > 0 and multiplier y_j > 0; the Lagrangian is
// f(x) - y^T c(x). As in Ipopt, bounds and constraints are relaxed by 1e-8 (bound_relax_factor)
// and the solution is projected into the original bounds, and a point whose KKT error is below
// 1e-6 is taken when no further progress can be made (acceptable_tol). Each iteration takes the Newton step of the
// perturbed KKT conditions
//   grad f - J^T y = 0,   c(x) - s = 0,   s_j y_j = mu,
// reduced to (H + J^T S^-1 Y J) dx = -(grad f - J^T y) - J^T S^-1 (S Y e - mu e + Y (c - s)), with H
// the Hessian of the Lagrangian (regularised by a multiple of I until the reduced matrix is
// positive definite), the fraction-to-the-boundary rule tau = max(0.99, 1 - mu) for s and y, and
// backtracking on the l1 merit f - mu sum log s + nu |c - s|_1. The barrier parameter starts at
// the start's mean complementarity s^T y / m, at most Ipopt's warm value 1e-6, and falls as in
// Ipopt's monotone strategy (mu <- max(tol / 10, min(mu / 5,
// mu^1.5)) once the barrier problem is solved to 10 mu). Converged when the scaled KKT error
// (dual and primal infeasibility, complementarity) is below the tolerance.
class WarmInteriorPoint {
 public:
  struct Result {
    bool converged = false;
    int iterations = 0;
    Eigen::Matrix<double, SliderPriorProblem::kNumVariables, 1> x;
    // In Ipopt's convention, so that Ipopt (or the next warm solve) can start from them.
    SliderPriorProblem::Multipliers multipliers;
    std::string status;  // "converged", or why not
  };

  WarmInteriorPoint(double tolerance, int max_iterations);

  // Solves `problem` (posed by SliderPriorProblem::Reset) from its InitialVariables and the
  // multipliers `start` (Ipopt's convention: constraint multipliers <= 0 for g >= 0).
  Result Solve(SliderPriorProblem* problem, const SliderPriorProblem::Multipliers& start) const;

 private:
  double tolerance_;
  int max_iterations_;
};

}  // namespace rcdpr::optim
