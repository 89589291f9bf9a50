#include "systems/analysis/linear_quadratic_regulator.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace rcdpr::systems {
namespace {

enum class Time { kContinuous, kDiscrete };

constexpr int kMaxIterations = 100;
// Symmetry, definiteness and rank are judged relative to the matrices' norms.
constexpr double kStructureTolerance = 1e-10;
// The accepted Riccati residual, relative to the size of the equation's terms.
constexpr double kResidualTolerance = 1e-8;

std::string Shape(const Eigen::MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

std::string Format(std::complex<double> value) {
  std::ostringstream text;
  text.precision(6);
  text << value.real() << (value.imag() < 0 ? "-" : "+") << std::abs(value.imag()) << "i";
  return text.str();
}

double Scale(const Eigen::MatrixXd& M) { return std::max(1.0, M.lpNorm<Eigen::Infinity>()); }

void CheckSymmetric(const char* caller, const char* name, const Eigen::MatrixXd& M) {
  if ((M - M.transpose()).lpNorm<Eigen::Infinity>() > kStructureTolerance * Scale(M)) {
    throw std::invalid_argument(std::string(caller) + ": " + name + " must be symmetric");
  }
}

void CheckProblem(const char* caller, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                  const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  const std::string sizes = " (A is " + Shape(A) + ", B " + Shape(B) + ", Q " + Shape(Q) + ", R " + Shape(R) + ")";
  if (n == 0 || A.cols() != n)
    throw std::invalid_argument(std::string(caller) + ": A must be square and non-empty" + sizes);
  if (B.rows() != n || m == 0) {
    throw std::invalid_argument(std::string(caller) + ": B must have as many rows as A and at least one column" +
                                sizes);
  }
  if (Q.rows() != n || Q.cols() != n)
    throw std::invalid_argument(std::string(caller) + ": Q must be the size of A" + sizes);
  if (R.rows() != m || R.cols() != m) {
    throw std::invalid_argument(std::string(caller) + ": R must be square with B's column count" + sizes);
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    throw std::invalid_argument(std::string(caller) + ": A, B, Q and R must be finite");
  }
  CheckSymmetric(caller, "Q", Q);
  CheckSymmetric(caller, "R", R);
  const double q_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (q_min < -kStructureTolerance * Scale(Q)) {
    throw std::invalid_argument(std::string(caller) + ": Q must be positive semidefinite, its smallest eigenvalue is " +
                                std::to_string(q_min));
  }
  const double r_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(R, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (!(r_min > kStructureTolerance * Scale(R))) {
    throw std::invalid_argument(std::string(caller) + ": R must be positive definite, its smallest eigenvalue is " +
                                std::to_string(r_min));
  }
}

bool IsStable(std::complex<double> eigenvalue, Time time, double margin) {
  return time == Time::kContinuous ? eigenvalue.real() < -margin : std::abs(eigenvalue) < 1.0 - margin;
}

// The Popov-Belevitch-Hautus test: every eigenvalue l of A that is not stable must leave
// [A - l I, B] of full row rank (the mode is reachable from the input).
void CheckStabilisable(const char* caller, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Time time) {
  const Eigen::Index n = A.rows();
  const Eigen::VectorXcd eigenvalues =
      Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(A.cast<std::complex<double>>(), false).eigenvalues();
  const double scale = Scale(A) + Scale(B);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (IsStable(eigenvalues[i], time, kStructureTolerance * scale)) continue;
    Eigen::MatrixXcd pencil(n, n + B.cols());
    pencil << A.cast<std::complex<double>>() - eigenvalues[i] * Eigen::MatrixXcd::Identity(n, n),
        B.cast<std::complex<double>>();
    const Eigen::VectorXd singular_values = Eigen::JacobiSVD<Eigen::MatrixXcd>(pencil).singularValues();
    if (singular_values[n - 1] < 1e-9 * scale) {
      throw std::runtime_error(std::string(caller) +
                               ": the pair (A, B) is not stabilisable: the mode of A at eigenvalue " +
                               Format(eigenvalues[i]) + " is not stable and not reachable from B");
    }
  }
}

void CheckClosedLoopStable(const char* caller, const Eigen::MatrixXd& closed_loop, Time time) {
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(closed_loop, false).eigenvalues();
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    if (!IsStable(eigenvalues[i], time, 0.0)) {
      throw std::runtime_error(std::string(caller) + ": no stabilising solution: A - B K keeps the eigenvalue " +
                               Format(eigenvalues[i]) +
                               " (is a mode of (Q, A) unobservable on the stability boundary?)");
    }
  }
}

void CheckResidual(const char* caller, double residual, double terms) {
  if (!(residual <= kResidualTolerance * std::max(terms, 1e-300))) {
    throw std::runtime_error(std::string(caller) + ": the Riccati equation is solved only to a relative residual of " +
                             std::to_string(residual / terms) + " (the problem is too ill-conditioned)");
  }
}

// sign(H) by the scaled Newton iteration Z <- (c Z + (c Z)^-1) / 2, c = |det Z|^(-1/N); scaling
// stops once the iterates are close, for the quadratic convergence near the end.
Eigen::MatrixXd MatrixSign(const char* caller, Eigen::MatrixXd Z) {
  const double N = static_cast<double>(Z.rows());
  bool scale = true;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const double log_det = lu.matrixLU().diagonal().array().abs().log().sum();
    const double c = scale ? std::exp(-log_det / N) : 1.0;
    const Eigen::MatrixXd next = 0.5 * (c * Z + lu.inverse() / c);
    if (!next.allFinite()) break;
    const double change = (next - Z).lpNorm<1>();
    const double size = next.lpNorm<1>();
    Z = next;
    if (change <= 1e-13 * size) return Z;
    if (change <= 1e-2 * size) scale = false;
  }
  throw std::runtime_error(std::string(caller) +
                           ": no stabilising solution: the Hamiltonian has eigenvalues on the imaginary axis (is a "
                           "mode of (Q, A) unobservable there?)");
}

}  // namespace

LqrSolution ContinuousLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R) {
  constexpr const char* kCaller = "ContinuousLqr";
  CheckProblem(kCaller, A, B, Q, R);
  CheckStabilisable(kCaller, A, B, Time::kContinuous);
  const Eigen::Index n = A.rows();
  const Eigen::LLT<Eigen::MatrixXd> r_factor(R);
  const Eigen::MatrixXd G = B * r_factor.solve(B.transpose());
  Eigen::MatrixXd hamiltonian(2 * n, 2 * n);
  hamiltonian << A, -G, -Q, -A.transpose();
  const Eigen::MatrixXd W = MatrixSign(kCaller, hamiltonian);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << W.topRightCorner(n, n), W.bottomRightCorner(n, n) + I;
  rhs << -(W.topLeftCorner(n, n) + I), -W.bottomLeftCorner(n, n);
  Eigen::MatrixXd S = lhs.colPivHouseholderQr().solve(rhs);
  S = 0.5 * (S + S.transpose()).eval();
  LqrSolution solution{r_factor.solve(B.transpose() * S), S};

  const Eigen::MatrixXd AtS = A.transpose() * S;
  const Eigen::MatrixXd SGS = S * G * S;
  CheckResidual(kCaller, (AtS + AtS.transpose() - SGS + Q).norm(), 2.0 * AtS.norm() + SGS.norm() + Q.norm());
  CheckClosedLoopStable(kCaller, A - B * solution.K, Time::kContinuous);
  return solution;
}

LqrSolution DiscreteLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R) {
  constexpr const char* kCaller = "DiscreteLqr";
  CheckProblem(kCaller, A, B, Q, R);
  CheckStabilisable(kCaller, A, B, Time::kDiscrete);
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd A_k = A;
  Eigen::MatrixXd G_k = B * R.llt().solve(B.transpose());
  Eigen::MatrixXd H_k = Q;
  bool converged = false;
  for (int iteration = 0; iteration < kMaxIterations && !converged; ++iteration) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(Eigen::MatrixXd::Identity(n, n) + G_k * H_k);
    const Eigen::MatrixXd w_A = w.solve(A_k);
    const Eigen::MatrixXd w_G = w.solve(G_k);
    const Eigen::MatrixXd H_next = H_k + A_k.transpose() * H_k * w_A;
    G_k = G_k + A_k * w_G * A_k.transpose();
    G_k = 0.5 * (G_k + G_k.transpose()).eval();
    A_k = A_k * w_A;
    if (!H_next.allFinite()) break;
    converged = (H_next - H_k).lpNorm<1>() <= 1e-14 * H_next.lpNorm<1>();
    H_k = 0.5 * (H_next + H_next.transpose());
  }
  if (!converged) {
    throw std::runtime_error(std::string(kCaller) +
                             ": no stabilising solution: the doubling iteration did not converge (is a mode of "
                             "(Q, A) unobservable on the unit circle?)");
  }
  const Eigen::MatrixXd& S = H_k;
  const Eigen::MatrixXd BtS = B.transpose() * S;
  LqrSolution solution{(R + BtS * B).ldlt().solve(BtS * A), S};

  const Eigen::MatrixXd AtSA = A.transpose() * S * A;
  const Eigen::MatrixXd correction = A.transpose() * BtS.transpose() * solution.K;
  CheckResidual(kCaller, (AtSA - correction + Q - S).norm(), AtSA.norm() + correction.norm() + Q.norm() + S.norm());
  CheckClosedLoopStable(kCaller, A - B * solution.K, Time::kDiscrete);
  return solution;
}

}  // namespace rcdpr::systems
