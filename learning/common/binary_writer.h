#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace rcdpr::learning {

// Appends fixed-width little-endian values to a byte string: the payload encoder of the checkpoint
// files (see checkpoint.h). Classes that are saved in checkpoints write themselves with it
// (`WriteTo(BinaryWriter*)`) and read themselves back with the matching BinaryReader.
class BinaryWriter {
 public:
  void WriteU32(uint32_t value);
  void WriteU64(uint64_t value);
  void WriteI64(int64_t value);
  void WriteF64(double value);
  void WriteBool(bool value);
  // Length (u64) then the bytes.
  void WriteString(const std::string& value);
  // Count (u64) then the raw float32 values.
  void WriteFloats(const float* data, int64_t count);
  // Rows and columns (u64 each) then the column-major values.
  void WriteMatrix(const Eigen::Ref<const Eigen::MatrixXf>& matrix);

  const std::string& bytes() const { return bytes_; }

 private:
  void Append(const void* data, size_t size);

  std::string bytes_;
};

}  // namespace rcdpr::learning
