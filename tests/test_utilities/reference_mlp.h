#pragma once

#include <cmath>

#include <Eigen/Core>

#include "learning/networks/mlp.h"

namespace rcdpr::test {

// An independent double-precision evaluation of an Mlp from its flat parameter vector (layout:
// per layer W column-major, then b), written with plain loops so that it shares no code with
// Mlp::Forward. `parameters` may differ from mlp.parameters() (finite differences perturb it).
inline Eigen::MatrixXd ReferenceForward(const learning::Mlp& mlp, const Eigen::VectorXd& parameters,
                                        const Eigen::MatrixXd& input) {
  Eigen::MatrixXd y = input;
  int offset = 0;
  for (int l = 0; l < mlp.num_layers(); ++l) {
    const int in = mlp.layer_sizes()[l];
    const int out = mlp.layer_sizes()[l + 1];
    Eigen::MatrixXd next(out, y.cols());
    for (int j = 0; j < y.cols(); ++j) {
      for (int r = 0; r < out; ++r) {
        double z = parameters[offset + out * in + r];
        for (int c = 0; c < in; ++c) z += parameters[offset + c * out + r] * y(c, j);
        switch (mlp.activations()[l]) {
          case learning::Activation::kIdentity: next(r, j) = z; break;
          case learning::Activation::kRelu: next(r, j) = z > 0.0 ? z : 0.0; break;
          case learning::Activation::kTanh: next(r, j) = std::tanh(z); break;
        }
      }
    }
    offset += out * (in + 1);
    y = next;
  }
  return y;
}

inline Eigen::MatrixXd ReferenceForward(const learning::Mlp& mlp, const Eigen::MatrixXd& input) {
  return ReferenceForward(mlp, mlp.parameters().cast<double>(), input);
}

}  // namespace rcdpr::test
