#include "learning/common/binary_writer.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "checkpoints are written in host order, which must be little-endian");

namespace rcdpr::learning {

void BinaryWriter::WriteU32(uint32_t value) { Append(&value, sizeof(value)); }

void BinaryWriter::WriteU64(uint64_t value) { Append(&value, sizeof(value)); }

void BinaryWriter::WriteI64(int64_t value) { Append(&value, sizeof(value)); }

void BinaryWriter::WriteF64(double value) { Append(&value, sizeof(value)); }

void BinaryWriter::WriteBool(bool value) { WriteU32(value ? 1 : 0); }

void BinaryWriter::WriteString(const std::string& value) {
  WriteU64(value.size());
  Append(value.data(), value.size());
}

void BinaryWriter::WriteFloats(const float* data, int64_t count) {
  WriteU64(static_cast<uint64_t>(count));
  Append(data, static_cast<size_t>(count) * sizeof(float));
}

void BinaryWriter::WriteMatrix(const Eigen::Ref<const Eigen::MatrixXf>& matrix) {
  WriteU64(static_cast<uint64_t>(matrix.rows()));
  WriteU64(static_cast<uint64_t>(matrix.cols()));
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
    Append(matrix.col(j).data(), static_cast<size_t>(matrix.rows()) * sizeof(float));
  }
}

void BinaryWriter::Append(const void* data, size_t size) { bytes_.append(static_cast<const char*>(data), size); }

}  // namespace rcdpr::learning
