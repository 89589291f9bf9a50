#include "learning/networks/mlp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "learning/common/random_generator.h"
#include "learning/networks/adam.h"
#include "systems/math/constants.h"
#include "tests/test_utilities/reference_mlp.h"

namespace rcdpr::learning {
namespace {

using test::ReferenceForward;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Eigen::MatrixXd RandomMatrix(int rows, int cols, uint64_t seed, double scale = 1.0) {
  RandomGenerator generator(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = scale * generator.Uniform(-1.0, 1.0);
  }
  return m;
}

// Checks the float analytic gradients of L = sum(weights .* output) against central finite
// differences of the double-precision reference network, for every parameter and every input.
void CheckGradients(Mlp mlp, int batch, uint64_t seed) {
  const Eigen::MatrixXd input = RandomMatrix(mlp.input_size(), batch, seed);
  const Eigen::MatrixXd weights = RandomMatrix(mlp.output_size(), batch, seed + 1);
  Mlp::Workspace workspace(mlp, batch);
  mlp.Forward(input.cast<float>(), &workspace);
  mlp.Backward(weights.cast<float>(), &workspace, Mlp::Gradients::kParametersAndInput);

  const Eigen::VectorXd p = mlp.parameters().cast<double>();
  const auto loss = [&](const Eigen::VectorXd& parameters, const Eigen::MatrixXd& x) {
    return (ReferenceForward(mlp, parameters, x).array() * weights.array()).sum();
  };
  // Small enough that no ReLU input crosses zero between the two evaluations for these draws.
  constexpr double kStep = 1e-6;
  // Float gradients carry ~1e-7 relative rounding per operation; sums over a batch grow that.
  const auto tolerance = [](double expected) { return 1e-4 + 1e-4 * std::abs(expected); };
  for (int i = 0; i < p.size(); ++i) {
    Eigen::VectorXd plus = p, minus = p;
    plus[i] += kStep;
    minus[i] -= kStep;
    const double expected = (loss(plus, input) - loss(minus, input)) / (2.0 * kStep);
    ASSERT_NEAR(mlp.gradient()[i], expected, tolerance(expected)) << "parameter " << i << " of " << mlp.DescribeShape();
  }
  for (int j = 0; j < batch; ++j) {
    for (int r = 0; r < mlp.input_size(); ++r) {
      Eigen::MatrixXd plus = input, minus = input;
      plus(r, j) += kStep;
      minus(r, j) -= kStep;
      const double expected = (loss(p, plus) - loss(p, minus)) / (2.0 * kStep);
      ASSERT_NEAR(workspace.input_gradient()(r, j), expected, tolerance(expected))
          << "input (" << r << ", " << j << ") of " << mlp.DescribeShape();
    }
  }
}

TEST(Mlp, ForwardMatchesReferenceForEveryActivation) {
  const Mlp mlp({3, 8, 6, 5, 2}, {Activation::kRelu, Activation::kTanh, Activation::kIdentity, Activation::kTanh}, 7);
  const Eigen::MatrixXd input = RandomMatrix(3, 9, 11, 2.0);
  Mlp::Workspace workspace(mlp, 9);
  const Eigen::MatrixXf& output = mlp.Forward(input.cast<float>(), &workspace);
  EXPECT_LT((output.cast<double>() - ReferenceForward(mlp, input)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Mlp, SingleLayerGradientsMatchFiniteDifferencesForEachActivation) {
  for (Activation activation : {Activation::kIdentity, Activation::kRelu, Activation::kTanh}) {
    SCOPED_TRACE(ActivationName(activation));
    CheckGradients(Mlp({4, 3}, {activation}, 3), 5, 21);
  }
}

// Layer widths that are multiples of 8 take the SIMD kernel path (dense_kernel.h), the others
// Eigen's products; these nets mix both, with every activation on each path.
TEST(Mlp, MultiLayerGradientsMatchFiniteDifferences) {
  CheckGradients(Mlp({3, 8, 6, 2}, {Activation::kRelu, Activation::kTanh, Activation::kIdentity}, 5), 7, 31);
  CheckGradients(Mlp({5, 16, 16, 1}, {Activation::kRelu, Activation::kRelu, Activation::kIdentity}, 6), 4, 41);
  CheckGradients(Mlp({3, 16, 16, 2}, {Activation::kRelu, Activation::kRelu, Activation::kTanh}, 8), 3, 51);
  CheckGradients(Mlp({3, 16, 8, 2}, {Activation::kTanh, Activation::kIdentity, Activation::kIdentity}, 9), 5, 61);
  CheckGradients(Mlp({8, 24, 16}, {Activation::kRelu, Activation::kTanh}, 10), 4, 71);
}

TEST(Mlp, InputOnlyBackwardLeavesParameterGradientAndMatchesFullBackward) {
  Mlp mlp({3, 8, 2}, {Activation::kTanh, Activation::kIdentity}, 2);
  const Eigen::MatrixXf input = RandomMatrix(3, 4, 1).cast<float>();
  const Eigen::MatrixXf weights = RandomMatrix(2, 4, 2).cast<float>();
  Mlp::Workspace workspace(mlp, 4);
  mlp.Forward(input, &workspace);
  mlp.Backward(weights, &workspace, Mlp::Gradients::kParametersAndInput);
  const Eigen::VectorXf parameter_gradient = mlp.gradient();
  const Eigen::MatrixXf input_gradient = workspace.input_gradient();
  mlp.Backward(2.0f * weights, &workspace, Mlp::Gradients::kInput);
  EXPECT_EQ(mlp.gradient(), parameter_gradient);
  EXPECT_TRUE(workspace.input_gradient().isApprox(2.0f * input_gradient));
}

TEST(Mlp, InitializationIsPyTorchDefaultAndDeterministic) {
  const Mlp a({4, 64, 1}, {Activation::kRelu, Activation::kIdentity}, 42);
  const Mlp b({4, 64, 1}, {Activation::kRelu, Activation::kIdentity}, 42);
  const Mlp c({4, 64, 1}, {Activation::kRelu, Activation::kIdentity}, 43);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_NE(a.parameters(), c.parameters());
  // Layer 0: fan_in 4, bound 1/2; layer 1: fan_in 64, bound 1/8; weights and biases alike.
  EXPECT_LE(a.weight(0).cwiseAbs().maxCoeff(), 0.5f);
  EXPECT_LE(a.bias(0).cwiseAbs().maxCoeff(), 0.5f);
  EXPECT_GT(a.weight(0).cwiseAbs().maxCoeff(), 0.45f);
  EXPECT_LE(a.weight(1).cwiseAbs().maxCoeff(), 0.125f);
  EXPECT_LE(a.bias(1).cwiseAbs().maxCoeff(), 0.125f);
  // U(-k, k) has variance k^2 / 3.
  const double variance = a.weight(0).cast<double>().array().square().mean();
  EXPECT_NEAR(variance, 0.25 / 3.0, 0.015);
  EXPECT_NEAR(a.weight(0).cast<double>().mean(), 0.0, 0.05);
}

TEST(Mlp, ParameterLayoutIsWeightThenBiasPerLayer) {
  const Mlp mlp({2, 3, 1}, {Activation::kRelu, Activation::kIdentity}, 1);
  ASSERT_EQ(mlp.num_parameters(), 2 * 3 + 3 + 3 * 1 + 1);
  EXPECT_EQ(mlp.weight(0)(1, 0), mlp.parameters()[1]);  // column-major: (row 1, col 0)
  EXPECT_EQ(mlp.weight(0)(0, 1), mlp.parameters()[3]);
  EXPECT_EQ(mlp.bias(0)(2), mlp.parameters()[8]);
  EXPECT_EQ(mlp.weight(1)(0, 2), mlp.parameters()[11]);
  EXPECT_EQ(mlp.bias(1)(0), mlp.parameters()[12]);
  EXPECT_EQ(mlp.DescribeShape(), "[2, 3, 1] relu-identity");
}

TEST(Mlp, WorkspacesOfDifferentBatchSizesGiveTheSameColumns) {
  const Mlp mlp({3, 16, 2}, {Activation::kRelu, Activation::kTanh}, 9);
  const Eigen::MatrixXf input = RandomMatrix(3, 6, 3).cast<float>();
  Mlp::Workspace batch(mlp, 6);
  Mlp::Workspace single(mlp, 1);
  const Eigen::MatrixXf output = mlp.Forward(input, &batch);
  for (int j = 0; j < 6; ++j) {
    EXPECT_LT((mlp.Forward(input.col(j), &single) - output.col(j)).cwiseAbs().maxCoeff(), 1e-6f);
  }
}

// A small tanh network fitted to sin(x) on [-pi, pi] with full-batch Adam must reach MSE < 1e-3.
TEST(Mlp, FitsSineWithAdam) {
  constexpr int kPoints = 64;
  using systems::kPi;
  Eigen::MatrixXf x(1, kPoints), y(1, kPoints);
  for (int j = 0; j < kPoints; ++j) {
    x(0, j) = static_cast<float>(-kPi + 2.0 * kPi * j / (kPoints - 1));
    y(0, j) = std::sin(x(0, j));
  }
  Mlp mlp({1, 32, 32, 1}, {Activation::kTanh, Activation::kTanh, Activation::kIdentity}, 3);
  Adam adam(mlp.num_parameters(), {1e-2, 0.9, 0.999, 1e-8});
  Mlp::Workspace workspace(mlp, kPoints);
  Eigen::MatrixXf gradient(1, kPoints);
  float mse = 0.0f;
  for (int step = 0; step < 1500; ++step) {
    gradient = mlp.Forward(x, &workspace) - y;
    mse = gradient.squaredNorm() / kPoints;
    gradient *= 2.0f / kPoints;
    mlp.Backward(gradient, &workspace);
    adam.Step(mlp.mutable_parameters(), mlp.gradient());
  }
  EXPECT_LT(mse, 1e-3f);
}

TEST(Mlp, RejectsInvalidShapesAndMisuse) {
  EXPECT_THAT([] { Mlp({3}, {}, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("at least an input and an output")));
  EXPECT_THAT(
      [] {
        Mlp({3, 0, 1}, {Activation::kRelu, Activation::kRelu}, 0);
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("layer sizes must be positive (got [3, 0, 1])")));
  EXPECT_THAT(
      [] {
        Mlp({3, 2}, {Activation::kRelu, Activation::kRelu}, 0);
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("one activation per layer (expected 1, got 2)")));
  Mlp mlp({3, 4, 2}, {Activation::kRelu, Activation::kIdentity}, 0);
  Mlp::Workspace workspace(mlp, 5);
  EXPECT_THAT([&] { mlp.Backward(Eigen::MatrixXf::Zero(2, 5), &workspace); },
              ThrowsMessage<std::logic_error>(HasSubstr("call Forward first")));
  EXPECT_THAT([&] { mlp.Forward(Eigen::MatrixXf::Zero(3, 4), &workspace); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Mlp::Forward: input has size 3x4 (expected 3x5)")));
  mlp.Forward(Eigen::MatrixXf::Zero(3, 5), &workspace);
  EXPECT_THAT([&] { mlp.Backward(Eigen::MatrixXf::Zero(1, 5), &workspace); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("output gradient has size 1x5 (expected 2x5)")));
  const Mlp other({3, 7, 2}, {Activation::kRelu, Activation::kIdentity}, 0);
  Mlp::Workspace other_workspace(other, 5);
  EXPECT_THAT([&] { mlp.Forward(Eigen::MatrixXf::Zero(3, 5), &other_workspace); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("workspace was made for layer sizes [3, 7, 2] (expected [3, 4, 2])")));
  EXPECT_THAT([&] { mlp.weight(2); }, ThrowsMessage<std::out_of_range>(HasSubstr("layer index 2 out of range")));
  EXPECT_THAT([] { ParseActivation("sigmoid"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("unknown activation 'sigmoid' (expected one of identity, relu, tanh)")));
}

}  // namespace
}  // namespace rcdpr::learning
