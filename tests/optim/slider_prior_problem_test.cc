#include "optim/slider_prior_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <IpIpoptApplication.hpp>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

using Variables = Eigen::Matrix<double, SliderPriorProblem::kNumVariables, 1>;
using Constraints = Eigen::Matrix<double, SliderPriorProblem::kNumConstraints, 1>;

Constraints G(SliderPriorProblem& problem, const Variables& x) {
  Constraints g;
  EXPECT_TRUE(
      problem.eval_g(SliderPriorProblem::kNumVariables, x.data(), true, SliderPriorProblem::kNumConstraints, g.data()));
  return g;
}

Variables RandomVariables(std::mt19937_64& engine) {
  std::uniform_real_distribution<double> slider(0.05, 0.5), unit(0.1, 0.9);
  Variables x;
  x << slider(engine), slider(engine), slider(engine), slider(engine), unit(engine) - 0.5, unit(engine),
      unit(engine) - 0.5, unit(engine);
  return x;
}

TEST(SliderPriorProblem, ConstraintJacobianMatchesFiniteDifferences) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 20; ++trial) {
    const SliderQuality quality(model, Eigen::Vector3d(0.4 + 0.01 * trial, 0.45, 0.0), {});
    const Variables x = RandomVariables(engine);
    SliderPriorProblem problem(quality, x.head<4>(), -1.0);
    Eigen::Matrix<double, SliderPriorProblem::kNumConstraints, SliderPriorProblem::kNumVariables, Eigen::RowMajor>
        jacobian;
    ASSERT_TRUE(problem.eval_jac_g(8, x.data(), true, 10, 80, nullptr, nullptr, jacobian.data()));
    constexpr double h = 1e-6;
    for (int j = 0; j < SliderPriorProblem::kNumVariables; ++j) {
      const Variables step = h * Variables::Unit(j);
      const Constraints column = (G(problem, x + step) - G(problem, x - step)) / (2 * h);
      EXPECT_LT((jacobian.col(j) - column).norm(), 1e-7) << "trial " << trial << ", variable " << j;
    }
  }
}

TEST(SliderPriorProblem, LagrangianHessianMatchesFiniteDifferencesOfTheJacobian) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  std::mt19937_64 engine(4);
  std::normal_distribution<double> multiplier;
  for (int trial = 0; trial < 20; ++trial) {
    const SliderQuality quality(model, Eigen::Vector3d(0.45, 0.38 + 0.01 * trial, 0.05), {});
    const Variables x = RandomVariables(engine);
    SliderPriorProblem problem(quality, x.head<4>(), -1.0);
    Constraints lambda;
    for (int c = 0; c < 10; ++c) lambda[c] = multiplier(engine);
    Eigen::Matrix<double, 36, 1> lower;
    ASSERT_TRUE(problem.eval_h(8, x.data(), true, 1.0, 10, lambda.data(), true, 36, nullptr, nullptr, lower.data()));
    Eigen::Matrix<double, 8, 8> hessian;
    for (int r = 0, e = 0; r < 8; ++r) {
      for (int c = 0; c <= r; ++c, ++e) hessian(r, c) = hessian(c, r) = lower[e];
    }
    // d/dx of J^T lambda (the objective is linear).
    auto gradient = [&](const Variables& at) {
      Eigen::Matrix<double, 10, 8, Eigen::RowMajor> jacobian;
      problem.eval_jac_g(8, at.data(), true, 10, 80, nullptr, nullptr, jacobian.data());
      return Variables(jacobian.transpose() * lambda);
    };
    constexpr double h = 1e-6;
    for (int j = 0; j < 8; ++j) {
      const Variables step = h * Variables::Unit(j);
      const Variables column = (gradient(x + step) - gradient(x - step)) / (2 * h);
      EXPECT_LT((hessian.col(j) - column).norm(), 1e-6 * std::max(1.0, column.norm()))
          << "trial " << trial << ", " << j;
    }
  }
}

TEST(SliderPriorProblem, ReformulationIsExactAtTheOptimum) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application = IpoptApplicationFactory();
  application->Options()->SetStringValue("sb", "yes");
  application->Options()->SetIntegerValue("print_level", 0);
  application->Options()->SetNumericValue("tol", 1e-10);
  ASSERT_EQ(application->Initialize(), Ipopt::Solve_Succeeded);
  for (const Eigen::Vector3d& pose :
       {Eigen::Vector3d(0.3, 0.4, 0.0), Eigen::Vector3d(0.55, 0.6, 0.1), Eigen::Vector3d(0.2, 0.6, 0.0)}) {
    const SliderQuality quality(model, pose, {});
    Ipopt::SmartPtr<SliderPriorProblem> problem = new SliderPriorProblem(quality, Eigen::Vector4d::Constant(0.2), 0.0);
    ASSERT_EQ(application->OptimizeTNLP(GetRawPtr(problem)), Ipopt::Solve_Succeeded);
    const Variables x = problem->solution();
    const cdpr::PoseQuality q = quality.Quality(x.head<4>());
    // The epigraph variables end at kappa and lambda themselves: the smooth problem is exact. Near
    // isotropy (lambda -> 1) the lambda constraint's slope in v vanishes, so there v matches lambda
    // only to the square root of the constraint tolerance.
    EXPECT_NEAR(x[6], q.kappa, 1e-7);
    EXPECT_NEAR(x[7], q.lambda, q.lambda > 0.99 ? 1e-4 : 1e-7);
    EXPECT_GT(q.kappa, 0.0);
    // A local optimum: no feasible coordinate step improves the true objective.
    for (int i = 0; i < 4; ++i) {
      for (double step : {-1e-4, 1e-4}) {
        Eigen::Vector4d moved = x.head<4>();
        moved[i] = std::clamp(moved[i] + step, 0.0, 0.57);
        EXPECT_LE(quality.Objective(moved), quality.Objective(x.head<4>()) + 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace rcdpr::optim
