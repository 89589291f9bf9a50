#pragma once

#include <Eigen/Core>

namespace rcdpr::systems {

// The optimal state feedback u = -K x of a linear system with quadratic cost, and the cost matrix
// S of the algebraic Riccati equation (the optimal cost from x is x' S x, S symmetric PSD).
struct LqrSolution {
  Eigen::MatrixXd K;  // m x n
  Eigen::MatrixXd S;  // n x n
};

// Continuous time: x' = A x + B u, cost integral of x'Qx + u'Ru. S is the stabilising solution of
// the CARE  A'S + S A - S B R^-1 B' S + Q = 0  and K = R^-1 B' S. S is read off the stable
// invariant subspace [I; S] of the Hamiltonian [[A, -B R^-1 B'], [-Q, -A']], found with the matrix
// sign function (Newton iteration with determinant scaling, Byers 1987): (sign(H) + I)[I; S] = 0.
//
// Both solvers throw std::invalid_argument for wrong sizes, a Q that is not symmetric PSD or an R
// that is not symmetric PD (naming the matrix and its sizes), and std::runtime_error when (A, B)
// is not stabilisable (naming the unreachable unstable eigenvalue) or when no stabilising solution
// exists (an unobservable mode of (Q, A) on the stability boundary). The result is checked: its
// Riccati residual is small against the equation's terms and A - B K is stable.
LqrSolution ContinuousLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& R);

// Discrete time: x[k+1] = A x[k] + B u[k], cost sum of x'Qx + u'Ru. S is the stabilising solution
// of the DARE  S = A'SA - A'SB (R + B'SB)^-1 B'SA + Q  and K = (R + B'SB)^-1 B'SA, found with the
// structured doubling algorithm (Chu, Fan, Lin 2005): with G = B R^-1 B', iterate
// A <- A (I + G H)^-1 A, G <- G + A (I + G H)^-1 G A', H <- H + A' H (I + G H)^-1 A from H = Q;
// H converges quadratically to S. Errors as for ContinuousLqr (stable meaning |eigenvalue| < 1).
LqrSolution DiscreteLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R);

}  // namespace rcdpr::systems
