#pragma once

#include <Eigen/Core>

namespace rcdpr::learning::internal {

// What DenseMultiply does with each result before storing it.
enum class DenseEpilogue {
  kNone,      // C = A B
  kBias,      // C = A B + bias
  kBiasRelu,  // C = max(A B + bias, 0)
  kReluMask,  // C = (A B) .* [Y > 0]: back-propagation through a ReLU layer with output Y
};

// The fast path of Mlp's products (forward W y + b with its activation, weight gradient delta y^T,
// and back-propagation W^T delta through a ReLU, with W^T transposed beforehand): C = epilogue(A B)
// with a register-tiled kernel on Eigen's SIMD packets. Compared with Eigen's general product it
// skips packing both operands and the zero fill of C, and applies bias, ReLU or the ReLU mask while
// the tile is still in registers; for the 64-unit layers of TD3 at batch 100 that is ~15-20% less
// time per product.
//
// A is m x k, column-major with leading dimension lda; B is read as B(p, j) = b[p * b_row_stride +
// j * b_col_stride] (so B or a transposed matrix); C is m x n, column-major with leading
// dimension ldc; `extra` is the bias (m entries) for kBias and kBiasRelu, and Y (m x n, column-
// major, leading dimension ld_extra) for kReluMask. Requires DenseKernelApplies(m); C must not
// overlap A, B or Y.
void DenseMultiply(const float* a, Eigen::Index lda, const float* b, Eigen::Index b_row_stride,
                   Eigen::Index b_col_stride, Eigen::Index m, Eigen::Index n, Eigen::Index k, DenseEpilogue epilogue,
                   const float* extra, Eigen::Index ld_extra, float* c, Eigen::Index ldc);

// True when m is a positive multiple of the SIMD packet size (8 floats with AVX).
bool DenseKernelApplies(Eigen::Index m);

// transposed (cols x rows) = a^T for a column-major rows x cols matrix `a`, by packet-sized square
// blocks transposed in registers (for 64x64 about ten times faster than Eigen's strided copy).
void Transpose(const Eigen::Ref<const Eigen::MatrixXf>& a, Eigen::MatrixXf* transposed);

}  // namespace rcdpr::learning::internal
