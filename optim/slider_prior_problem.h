#pragma once

#include <Eigen/Core>
#include <IpTNLP.hpp>

#include "optim/slider_quality.h"

namespace rcdpr::optim {

// The slider prior of Section VI-C.1 as an Ipopt NLP: maximise w_kappa kappa + w_lambda lambda over
// the slider positions l in their rail bounds, in an exact smooth reformulation of the non-smooth
// eqs. (4) and (5). Variables x = [l (4), t, u, k, v]:
//   s z_i(l) - t >= 0,  u - s z_i(l) >= 0   (t <= min z, u >= max z, with z oriented by s = +-1)
//   t - k u >= 0                             (k <= min z / max z: at the optimum k = kappa)
//   det G (1 + v^2)^2 - v^2 (tr G)^2 >= 0    (v <= lambda, since r / (1 + r)^2 = det G / tr G^2
//                                             increases with r = sigma_min^2 / sigma_max^2)
// and the objective -(w_kappa k + w_lambda v). Where kappa > 0 this is exact; elsewhere k is
// min z (u at its bound 1) and the optimum still moves toward wrench feasibility. With a kappa
// lower bound >= 0 it requires wrench feasibility. First and second derivatives are analytic
// (SliderQuality), so Ipopt takes Newton steps with the exact Hessian of the Lagrangian.
class SliderPriorProblem final : public Ipopt::TNLP {
 public:
  static constexpr int kNumVariables = 8;
  static constexpr int kNumConstraints = 10;

  // `start`: the initial slider positions; `kappa_lower_bound`: -1 for none.
  SliderPriorProblem(const SliderQuality& quality, const Eigen::Vector4d& start, double kappa_lower_bound);
  // Poses a new problem of the same shape, so that one Ipopt application can re-solve it with
  // ReOptimizeTNLP (which keeps its linear solver instead of setting MUMPS up again).
  void Reset(const SliderQuality& quality, const Eigen::Vector4d& start, double kappa_lower_bound);
  // Bound and constraint multipliers of the last solve, offered as the start of the next one
  // (Ipopt's warm_start_init_point); `start`'s slack variables are used with them.
  struct Multipliers {
    Eigen::Matrix<double, kNumVariables, 1> lower = Eigen::Matrix<double, kNumVariables, 1>::Zero();
    Eigen::Matrix<double, kNumVariables, 1> upper = Eigen::Matrix<double, kNumVariables, 1>::Zero();
    Eigen::Matrix<double, kNumConstraints, 1> constraints = Eigen::Matrix<double, kNumConstraints, 1>::Zero();
  };
  const Multipliers& multipliers() const { return multipliers_; }
  void SetStartMultipliers(const Multipliers& multipliers) { start_multipliers_ = multipliers; }

  // The variables at `sliders` as the starting point uses them (t, u, k, v from the sliders).
  Eigen::Matrix<double, kNumVariables, 1> InitialVariables(const Eigen::Vector4d& sliders) const;
  double orientation() const { return orientation_; }

  // After a solve.
  const Eigen::Matrix<double, kNumVariables, 1>& solution() const { return solution_; }
  Ipopt::SolverReturn status() const { return status_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_l,
                          Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& objective) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* gradient) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* rows, Ipopt::Index* columns, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* rows,
              Ipopt::Index* columns, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_l,
                         const Ipopt::Number* z_u, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number objective, const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* quantities) override;

 private:
  // Evaluates SliderQuality (with second derivatives) at the sliders of x unless they are the last
  // ones; false if degenerate.
  bool Update(const Ipopt::Number* x);

  const SliderQuality* quality_;
  Eigen::Vector4d start_;
  double kappa_lower_bound_;
  double orientation_ = 1.0;
  Eigen::Vector4d evaluated_sliders_ = Eigen::Vector4d::Constant(-1e300);
  SliderQuality::Evaluation evaluation_;
  Eigen::Matrix<double, kNumVariables, 1> solution_;
  Multipliers multipliers_;
  Multipliers start_multipliers_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
};

}  // namespace rcdpr::optim
