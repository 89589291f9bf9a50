#include "learning/networks/dense_kernel.h"

#include <gtest/gtest.h>

namespace rcdpr::learning::internal {
namespace {

// The kernel against Eigen's product for row counts that exercise the 4-packet blocks and the
// single-packet remainder, column counts around the 3-column tile, depths from 1 up, both layouts
// of B and every epilogue.
TEST(DenseKernel, MatchesEigenForAllShapesLayoutsAndEpilogues) {
  int packet = 1;
  while (!DenseKernelApplies(packet)) ++packet;
  for (int m : {packet, 2 * packet, 3 * packet, 4 * packet, 5 * packet, 8 * packet, 9 * packet}) {
    for (int n : {1, 2, 3, 4, 5, 7, 100}) {
      for (int k : {1, 3, 64, 65}) {
        SCOPED_TRACE(::testing::Message() << "m " << m << ", n " << n << ", k " << k);
        const Eigen::MatrixXf a = Eigen::MatrixXf::Random(m, k);
        const Eigen::MatrixXf b = Eigen::MatrixXf::Random(k, n);
        const Eigen::MatrixXf b_transposed = b.transpose();
        const Eigen::VectorXf bias = Eigen::VectorXf::Random(m);
        const Eigen::MatrixXf y = Eigen::MatrixXf::Random(m, n);  // about half positive
        const Eigen::MatrixXf product = a * b;
        const float tolerance = 1e-5f * static_cast<float>(k);
        Eigen::MatrixXf c(m, n);

        DenseMultiply(a.data(), m, b.data(), 1, k, m, n, k, DenseEpilogue::kNone, nullptr, 0, c.data(), m);
        EXPECT_LT((c - product).cwiseAbs().maxCoeff(), tolerance) << "B column-major, no epilogue";
        DenseMultiply(a.data(), m, b_transposed.data(), n, 1, m, n, k, DenseEpilogue::kNone, nullptr, 0, c.data(), m);
        EXPECT_LT((c - product).cwiseAbs().maxCoeff(), tolerance) << "B read transposed";

        const Eigen::MatrixXf biased = product.colwise() + bias;
        DenseMultiply(a.data(), m, b.data(), 1, k, m, n, k, DenseEpilogue::kBias, bias.data(), 0, c.data(), m);
        EXPECT_LT((c - biased).cwiseAbs().maxCoeff(), tolerance) << "bias";
        DenseMultiply(a.data(), m, b.data(), 1, k, m, n, k, DenseEpilogue::kBiasRelu, bias.data(), 0, c.data(), m);
        EXPECT_LT((c - biased.cwiseMax(0.0f)).cwiseAbs().maxCoeff(), tolerance) << "bias and ReLU";
        DenseMultiply(a.data(), m, b.data(), 1, k, m, n, k, DenseEpilogue::kReluMask, y.data(), m, c.data(), m);
        const Eigen::MatrixXf masked = (y.array() > 0.0f).select(product, 0.0f);
        EXPECT_LT((c - masked).cwiseAbs().maxCoeff(), tolerance) << "ReLU mask";
      }
    }
  }
}

// Leading dimensions larger than the row counts (blocks of bigger matrices).
TEST(DenseKernel, HonoursLeadingDimensions) {
  int packet = 1;
  while (!DenseKernelApplies(packet)) ++packet;
  const int m = 2 * packet, n = 5, k = 7;
  const Eigen::MatrixXf a_storage = Eigen::MatrixXf::Random(m + 3, k);
  const Eigen::MatrixXf b_storage = Eigen::MatrixXf::Random(k + 2, n);
  Eigen::MatrixXf c_storage = Eigen::MatrixXf::Constant(m + 1, n, 42.0f);
  DenseMultiply(a_storage.data(), m + 3, b_storage.data(), 1, k + 2, m, n, k, DenseEpilogue::kNone, nullptr, 0,
                c_storage.data(), m + 1);
  const Eigen::MatrixXf expected = a_storage.topRows(m) * b_storage.topRows(k);
  EXPECT_LT((c_storage.topRows(m) - expected).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_EQ(c_storage.bottomRows(1), Eigen::MatrixXf::Constant(1, n, 42.0f));  // untouched
  EXPECT_FALSE(DenseKernelApplies(0));
  EXPECT_FALSE(DenseKernelApplies(packet + 1) && packet > 1);
}

TEST(DenseKernel, TransposeMatchesEigen) {
  for (int rows : {1, 3, 8, 16, 17, 64, 70}) {
    for (int cols : {1, 5, 8, 24, 64, 65}) {
      const Eigen::MatrixXf a = Eigen::MatrixXf::Random(rows, cols);
      Eigen::MatrixXf transposed = Eigen::MatrixXf::Constant(cols, rows, 7.0f);
      Transpose(a, &transposed);
      EXPECT_EQ(transposed, a.transpose()) << rows << "x" << cols;
    }
  }
}

}  // namespace
}  // namespace rcdpr::learning::internal
