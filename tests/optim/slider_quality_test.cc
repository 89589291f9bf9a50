#include "optim/slider_quality.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

class SliderQualityTest : public ::testing::Test {
 protected:
  cdpr::CdprModel model_{test::DefaultConfig().robot};
  std::mt19937_64 engine_{11};
  Eigen::Vector3d RandomPose() {
    std::uniform_real_distribution<double> position(0.2, 0.66), angle(-0.2, 0.2);
    return {position(engine_), position(engine_), angle(engine_)};
  }
  Eigen::Vector4d RandomSliders() {
    std::uniform_real_distribution<double> slider(0.02, 0.55);
    return {slider(engine_), slider(engine_), slider(engine_), slider(engine_)};
  }
};

TEST_F(SliderQualityTest, FirstDerivativesMatchCentralDifferences) {
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 40; ++trial) {
    const SliderQuality quality(model_, RandomPose(), {});
    const Eigen::Vector4d l = RandomSliders();
    const auto e = quality.Evaluate(l);
    ASSERT_FALSE(e.degenerate);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector4d step = h * Eigen::Vector4d::Unit(i);
      const auto plus = quality.Evaluate(l + step), minus = quality.Evaluate(l - step);
      const Eigen::Vector4d dz = (plus.null_vector - minus.null_vector) / (2 * h);
      EXPECT_LT((e.null_vector_jacobian.col(i) - dz).norm(), 1e-7) << "trial " << trial << ", slider " << i;
      const double ddet = (plus.gram_determinant - minus.gram_determinant) / (2 * h);
      EXPECT_NEAR(e.gram_determinant_gradient[i], ddet, 1e-7);
      EXPECT_NEAR(plus.gram_trace, 4.0, 1e-12);  // sum of four squared unit vectors
    }
  }
}

TEST_F(SliderQualityTest, SecondDerivativesMatchDifferencesOfTheFirst) {
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 40; ++trial) {
    const SliderQuality quality(model_, RandomPose(), {});
    const Eigen::Vector4d l = RandomSliders();
    const auto e = quality.Evaluate(l, true);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector4d step = h * Eigen::Vector4d::Unit(i);
      const auto plus = quality.Evaluate(l + step), minus = quality.Evaluate(l - step);
      for (int j = 0; j < 4; ++j) {
        const Eigen::Vector4d column =
            (plus.null_vector_jacobian.row(j) - minus.null_vector_jacobian.row(j)).transpose() / (2 * h);
        EXPECT_LT((e.null_vector_hessians[j].col(i) - column).norm(), 1e-6) << "trial " << trial << ", z_" << j;
      }
      const Eigen::Vector4d det_column = (plus.gram_determinant_gradient - minus.gram_determinant_gradient) / (2 * h);
      EXPECT_LT((e.gram_determinant_hessian.col(i) - det_column).norm(), 1e-6);
    }
    for (int j = 0; j < 4; ++j)
      EXPECT_LT((e.null_vector_hessians[j] - e.null_vector_hessians[j].transpose()).norm(), 1e-9);
  }
}

TEST_F(SliderQualityTest, ObjectiveIsTheWeightedSumOfEquationsFourAndFive) {
  const Eigen::Vector3d pose = RandomPose();
  const Eigen::Vector4d l = RandomSliders();
  const SliderQuality quality(model_, pose, {2.0, 0.5});
  const cdpr::PoseQuality q = model_.CalcPoseQuality(pose, l);
  EXPECT_DOUBLE_EQ(quality.Objective(l), 2.0 * q.kappa + 0.5 * q.lambda);
  EXPECT_LT((quality.Evaluate(l).null_vector.cwiseAbs() - q.null_vector.cwiseAbs()).norm(), 1e-12);
}

}  // namespace
}  // namespace rcdpr::optim
