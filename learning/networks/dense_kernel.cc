#include "learning/networks/dense_kernel.h"

namespace rcdpr::learning::internal {
namespace {

using Packet = Eigen::internal::packet_traits<float>::type;
constexpr int kPacketSize = Eigen::internal::packet_traits<float>::size;
// Tile of kRowPackets packets (32 rows with AVX) by kTileColumns columns: 12 accumulators, four
// A loads and one broadcast per step of k fit the 16 AVX registers.
constexpr int kRowPackets = 4;
constexpr int kTileColumns = 3;

// One tile: rows [0, RowPackets * kPacketSize) and columns [0, Columns) of C. Everything that
// shapes the loops is a template parameter, so that the accumulators stay in registers.
template <DenseEpilogue epilogue, int RowPackets, int Columns>
void Tile(const float* a, Eigen::Index lda, const float* b, Eigen::Index b_row_stride, Eigen::Index b_col_stride,
          Eigen::Index k, const float* extra, Eigen::Index ld_extra, float* c, Eigen::Index ldc) {
  using Eigen::internal::ploadu;
  using Eigen::internal::pmadd;
  using Eigen::internal::pset1;
  constexpr bool has_bias = epilogue == DenseEpilogue::kBias || epilogue == DenseEpilogue::kBiasRelu;
  Packet accumulator[Columns][RowPackets];
  for (int i = 0; i < RowPackets; ++i) {
    Packet initial = pset1<Packet>(0.0f);
    if constexpr (has_bias) initial = ploadu<Packet>(extra + i * kPacketSize);
    for (int j = 0; j < Columns; ++j) accumulator[j][i] = initial;
  }
  for (Eigen::Index p = 0; p < k; ++p) {
    Packet column[RowPackets];
    for (int i = 0; i < RowPackets; ++i) column[i] = ploadu<Packet>(a + p * lda + i * kPacketSize);
    for (int j = 0; j < Columns; ++j) {
      const Packet scalar = pset1<Packet>(b[p * b_row_stride + j * b_col_stride]);
      for (int i = 0; i < RowPackets; ++i) accumulator[j][i] = pmadd(column[i], scalar, accumulator[j][i]);
    }
  }
  const Packet zero = pset1<Packet>(0.0f);
  for (int j = 0; j < Columns; ++j) {
    for (int i = 0; i < RowPackets; ++i) {
      Packet value = accumulator[j][i];
      if constexpr (epilogue == DenseEpilogue::kBiasRelu) {
        value = Eigen::internal::pmax(value, zero);
      } else if constexpr (epilogue == DenseEpilogue::kReluMask) {
        const Packet y = ploadu<Packet>(extra + j * ld_extra + i * kPacketSize);
        value = Eigen::internal::pand(value, Eigen::internal::pcmp_lt(zero, y));
      }
      Eigen::internal::pstoreu(c + j * ldc + i * kPacketSize, value);
    }
  }
}

// Rows [0, RowPackets * kPacketSize) of C, all columns.
template <DenseEpilogue epilogue, int RowPackets>
void RowBlock(const float* a, Eigen::Index lda, const float* b, Eigen::Index b_row_stride, Eigen::Index b_col_stride,
              Eigen::Index n, Eigen::Index k, const float* extra, Eigen::Index ld_extra, float* c, Eigen::Index ldc) {
  // The bias is per row; Y moves with the columns.
  const Eigen::Index extra_column_step = epilogue == DenseEpilogue::kReluMask ? ld_extra : 0;
  Eigen::Index j = 0;
  for (; j + kTileColumns <= n; j += kTileColumns) {
    Tile<epilogue, RowPackets, kTileColumns>(a, lda, b + j * b_col_stride, b_row_stride, b_col_stride, k,
                                             extra + j * extra_column_step, ld_extra, c + j * ldc, ldc);
  }
  for (; j < n; ++j) {
    Tile<epilogue, RowPackets, 1>(a, lda, b + j * b_col_stride, b_row_stride, b_col_stride, k,
                                  extra + j * extra_column_step, ld_extra, c + j * ldc, ldc);
  }
}

template <DenseEpilogue epilogue>
void Multiply(const float* a, Eigen::Index lda, const float* b, Eigen::Index b_row_stride, Eigen::Index b_col_stride,
              Eigen::Index m, Eigen::Index n, Eigen::Index k, const float* extra, Eigen::Index ld_extra, float* c,
              Eigen::Index ldc) {
  constexpr Eigen::Index kBlockRows = kRowPackets * kPacketSize;
  Eigen::Index i = 0;
  for (; i + kBlockRows <= m; i += kBlockRows) {
    RowBlock<epilogue, kRowPackets>(a + i, lda, b, b_row_stride, b_col_stride, n, k,
                                    extra == nullptr ? nullptr : extra + i, ld_extra, c + i, ldc);
  }
  for (; i < m; i += kPacketSize) {
    RowBlock<epilogue, 1>(a + i, lda, b, b_row_stride, b_col_stride, n, k, extra == nullptr ? nullptr : extra + i,
                          ld_extra, c + i, ldc);
  }
}

}  // namespace

bool DenseKernelApplies(Eigen::Index m) { return m > 0 && m % kPacketSize == 0; }

void Transpose(const Eigen::Ref<const Eigen::MatrixXf>& a, Eigen::MatrixXf* transposed) {
  const Eigen::Index rows = a.rows();
  const Eigen::Index cols = a.cols();
  const Eigen::Index block_rows = rows - rows % kPacketSize;
  const Eigen::Index block_cols = cols - cols % kPacketSize;
  float* out = transposed->data();
  const Eigen::Index ld_out = transposed->rows();
  const float* in = a.data();
  const Eigen::Index ld_in = a.outerStride();
  // GCC warns that the vector type's alignment attribute is dropped in the template argument;
  // Eigen silences the same warning for its own uses of PacketBlock. Alignment is not relied on.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
  Eigen::internal::PacketBlock<Packet, kPacketSize> block;
#pragma GCC diagnostic pop
  for (Eigen::Index c = 0; c < block_cols; c += kPacketSize) {
    for (Eigen::Index r = 0; r < block_rows; r += kPacketSize) {
      for (int q = 0; q < kPacketSize; ++q) block.packet[q] = Eigen::internal::ploadu<Packet>(in + (c + q) * ld_in + r);
      Eigen::internal::ptranspose(block);
      for (int q = 0; q < kPacketSize; ++q) Eigen::internal::pstoreu(out + (r + q) * ld_out + c, block.packet[q]);
    }
  }
  // Edges that do not fill a block.
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = c < block_cols ? block_rows : 0; r < rows; ++r) out[r * ld_out + c] = in[c * ld_in + r];
  }
}

void DenseMultiply(const float* a, Eigen::Index lda, const float* b, Eigen::Index b_row_stride,
                   Eigen::Index b_col_stride, Eigen::Index m, Eigen::Index n, Eigen::Index k, DenseEpilogue epilogue,
                   const float* extra, Eigen::Index ld_extra, float* c, Eigen::Index ldc) {
  switch (epilogue) {
    case DenseEpilogue::kNone:
      return Multiply<DenseEpilogue::kNone>(a, lda, b, b_row_stride, b_col_stride, m, n, k, extra, ld_extra, c, ldc);
    case DenseEpilogue::kBias:
      return Multiply<DenseEpilogue::kBias>(a, lda, b, b_row_stride, b_col_stride, m, n, k, extra, ld_extra, c, ldc);
    case DenseEpilogue::kBiasRelu:
      return Multiply<DenseEpilogue::kBiasRelu>(a, lda, b, b_row_stride, b_col_stride, m, n, k, extra, ld_extra, c,
                                                ldc);
    case DenseEpilogue::kReluMask:
      return Multiply<DenseEpilogue::kReluMask>(a, lda, b, b_row_stride, b_col_stride, m, n, k, extra, ld_extra, c,
                                                ldc);
  }
}

}  // namespace rcdpr::learning::internal
