#include "systems/analysis/linear_quadratic_regulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Eigen::MatrixXd Scalar(double value) { return Eigen::MatrixXd::Constant(1, 1, value); }

// Entries uniform on [-1, 1] from a fixed seed (std::mt19937's sequence is specified).
Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937* engine) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < M.size(); ++i) M.data()[i] = 2.0 * std::generate_canonical<double, 53>(*engine) - 1.0;
  return M;
}

TEST(ContinuousLqr, ScalarMatchesTheClosedForm) {
  for (double a : {-2.0, 0.0, 1.5}) {
    const double b = 0.7, q = 3.0, r = 0.4;
    const LqrSolution lqr = ContinuousLqr(Scalar(a), Scalar(b), Scalar(q), Scalar(r));
    const double s = (a * r + std::sqrt(a * a * r * r + b * b * q * r)) / (b * b);
    EXPECT_NEAR(lqr.S(0, 0), s, 1e-12 * s) << "a = " << a;
    EXPECT_NEAR(lqr.K(0, 0), b * s / r, 1e-12 * s) << "a = " << a;
  }
}

TEST(ContinuousLqr, DoubleIntegratorMatchesTheClosedForm) {
  Eigen::MatrixXd A(2, 2), S(2, 2), K(1, 2);
  A << 0.0, 1.0, 0.0, 0.0;
  S << std::sqrt(3.0), 1.0, 1.0, std::sqrt(3.0);
  K << 1.0, std::sqrt(3.0);
  const LqrSolution lqr = ContinuousLqr(A, Eigen::Vector2d(0.0, 1.0), Eigen::Matrix2d::Identity(), Scalar(1.0));
  EXPECT_LT((lqr.S - S).norm(), 1e-12);
  EXPECT_LT((lqr.K - K).norm(), 1e-12);
}

TEST(ContinuousLqr, RandomUnstableSystemSolvesTheCare) {
  std::mt19937 engine(15);
  const Eigen::MatrixXd A = 2.0 * RandomMatrix(4, 4, &engine) + Eigen::MatrixXd::Identity(4, 4);
  const Eigen::MatrixXd B = RandomMatrix(4, 2, &engine);
  const Eigen::MatrixXd M = RandomMatrix(4, 4, &engine);
  const Eigen::MatrixXd Q = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(4, 4);
  const Eigen::MatrixXd R = Eigen::Vector2d(0.5, 2.0).asDiagonal();
  ASSERT_GT(Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff(), 0.0) << "A should be unstable";
  const LqrSolution lqr = ContinuousLqr(A, B, Q, R);
  const Eigen::MatrixXd residual =
      A.transpose() * lqr.S + lqr.S * A - lqr.S * B * R.inverse() * B.transpose() * lqr.S + Q;
  EXPECT_LT(residual.norm(), 1e-9 * lqr.S.norm());
  EXPECT_LT((lqr.K - R.inverse() * B.transpose() * lqr.S).norm(), 1e-12 * lqr.K.norm());
  EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(A - B * lqr.K).eigenvalues().real().maxCoeff(), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lqr.S).eigenvalues().minCoeff(), 0.0);
}

TEST(DiscreteLqr, ScalarMatchesTheClosedForm) {
  for (double a : {0.5, 1.0, 1.8}) {
    const double b = 0.7, q = 3.0, r = 0.4;
    // s (r + b^2 s) = a^2 r s + q (r + b^2 s): the positive root of b^2 s^2 + (r - a^2 r - q b^2) s - q r.
    const double p = r - a * a * r - q * b * b;
    const double s = (-p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
    const LqrSolution lqr = DiscreteLqr(Scalar(a), Scalar(b), Scalar(q), Scalar(r));
    EXPECT_NEAR(lqr.S(0, 0), s, 1e-12 * s) << "a = " << a;
    EXPECT_NEAR(lqr.K(0, 0), b * s * a / (r + b * b * s), 1e-12 * s) << "a = " << a;
  }
}

TEST(DiscreteLqr, MatchesTheRiccatiDifferenceEquationIteratedToConvergence) {
  std::mt19937 engine(7);
  Eigen::MatrixXd A = RandomMatrix(3, 3, &engine);
  A *= 1.2 / Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().cwiseAbs().maxCoeff();  // spectral radius 1.2
  const Eigen::MatrixXd B = RandomMatrix(3, 1, &engine);
  const Eigen::MatrixXd Q = Eigen::Vector3d(1.0, 0.5, 2.0).asDiagonal();
  const Eigen::MatrixXd R = Scalar(0.3);
  // Brute force: S <- A'SA - A'SB (R + B'SB)^-1 B'SA + Q from S = Q, many times over (kept
  // symmetric, without which rounding makes the plain recursion diverge).
  Eigen::MatrixXd S = Q;
  for (int k = 0; k < 5000; ++k) {
    const Eigen::MatrixXd BtSA = B.transpose() * S * A;
    S = A.transpose() * S * A - BtSA.transpose() * (R + B.transpose() * S * B).inverse() * BtSA + Q;
    S = 0.5 * (S + S.transpose()).eval();
  }
  const LqrSolution lqr = DiscreteLqr(A, B, Q, R);
  EXPECT_LT((lqr.S - S).norm(), 1e-10 * S.norm());
  EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(A - B * lqr.K).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(Lqr, RejectsMalformedProblems) {
  const Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d B(0.0, 1.0);
  const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  EXPECT_THAT([&] { ContinuousLqr(A, B, Eigen::Matrix3d::Identity(), Scalar(1.0)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("ContinuousLqr: Q must be the size of A (A is 2x2, B 2x1, Q 3x3, R 1x1)")));
  EXPECT_THAT([&] { DiscreteLqr(A, B, Q, Eigen::Matrix2d::Identity()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("DiscreteLqr: R must be square with B's column count")));
  Eigen::Matrix2d asymmetric = Q;
  asymmetric(0, 1) = 0.5;
  EXPECT_THAT([&] { ContinuousLqr(A, B, asymmetric, Scalar(1.0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ContinuousLqr: Q must be symmetric")));
  EXPECT_THAT([&] { ContinuousLqr(A, B, -Q, Scalar(1.0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Q must be positive semidefinite")));
  EXPECT_THAT([&] { DiscreteLqr(A, B, Q, Scalar(0.0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("DiscreteLqr: R must be positive definite")));
}

TEST(Lqr, RejectsUnstabilisablePairs) {
  // The first mode is unstable (continuous: eigenvalue 1; discrete: 2) and B does not reach it.
  EXPECT_THAT(
      [&] {
        ContinuousLqr(Eigen::Vector2d(1.0, -1.0).asDiagonal().toDenseMatrix(), Eigen::Vector2d(0.0, 1.0),
                      Eigen::Matrix2d::Identity(), Scalar(1.0));
      },
      ThrowsMessage<std::runtime_error>(
          HasSubstr("ContinuousLqr: the pair (A, B) is not stabilisable: the mode of A at eigenvalue 1+0i")));
  EXPECT_THAT(
      [&] {
        DiscreteLqr(Eigen::Vector2d(2.0, 0.5).asDiagonal().toDenseMatrix(), Eigen::Vector2d(0.0, 1.0),
                    Eigen::Matrix2d::Identity(), Scalar(1.0));
      },
      ThrowsMessage<std::runtime_error>(
          HasSubstr("DiscreteLqr: the pair (A, B) is not stabilisable: the mode of A at eigenvalue 2+0i")));
}

TEST(Lqr, RejectsAModeUnobservableOnTheStabilityBoundary) {
  // x' = u with no state cost: the optimal u is 0, which leaves the pole at 0 (continuous) or 1
  // (discrete), so no stabilising solution exists.
  EXPECT_THAT([&] { ContinuousLqr(Scalar(0.0), Scalar(1.0), Scalar(0.0), Scalar(1.0)); },
              ThrowsMessage<std::runtime_error>(HasSubstr("ContinuousLqr: no stabilising solution")));
  EXPECT_THAT([&] { DiscreteLqr(Scalar(1.0), Scalar(1.0), Scalar(0.0), Scalar(1.0)); },
              ThrowsMessage<std::runtime_error>(HasSubstr("DiscreteLqr: no stabilising solution")));
}

}  // namespace
}  // namespace rcdpr::systems
