#include "learning/common/binary_reader.h"

#include <cstring>
#include <stdexcept>
#include <utility>

namespace rcdpr::learning {

BinaryReader::BinaryReader(std::string bytes, std::string context)
    : bytes_(std::move(bytes)), context_(std::move(context)) {}

uint32_t BinaryReader::ReadU32(const char* what) { return ReadScalar<uint32_t>(what); }
uint64_t BinaryReader::ReadU64(const char* what) { return ReadScalar<uint64_t>(what); }
int64_t BinaryReader::ReadI64(const char* what) { return ReadScalar<int64_t>(what); }
double BinaryReader::ReadF64(const char* what) { return ReadScalar<double>(what); }

bool BinaryReader::ReadBool(const char* what) {
  const uint32_t value = ReadU32(what);
  if (value > 1)
    Fail(std::string("corrupt payload: ") + what + " is not a boolean (got " + std::to_string(value) + ")");
  return value == 1;
}

std::string BinaryReader::ReadString(const char* what) {
  const uint64_t size = ReadU64(what);
  if (size > bytes_.size() - position_) {
    Fail(std::string("truncated payload: ") + what + " needs " + std::to_string(size) + " bytes (only " +
         std::to_string(bytes_.size() - position_) + " left)");
  }
  std::string value = bytes_.substr(position_, size);
  position_ += size;
  return value;
}

void BinaryReader::ReadFloats(const char* what, float* data, int64_t count) {
  const uint64_t stored = ReadU64(what);
  if (stored != static_cast<uint64_t>(count)) {
    Fail(std::string("wrong shape: ") + what + " has " + std::to_string(stored) + " values (expected " +
         std::to_string(count) + ")");
  }
  Take(what, data, static_cast<size_t>(count) * sizeof(float));
}

void BinaryReader::ReadMatrix(const char* what, Eigen::Ref<Eigen::MatrixXf> matrix) {
  const uint64_t rows = ReadU64(what);
  const uint64_t cols = ReadU64(what);
  if (rows != static_cast<uint64_t>(matrix.rows()) || cols != static_cast<uint64_t>(matrix.cols())) {
    Fail(std::string("wrong shape: ") + what + " is " + std::to_string(rows) + "x" + std::to_string(cols) +
         " (expected " + std::to_string(matrix.rows()) + "x" + std::to_string(matrix.cols()) + ")");
  }
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
    Take(what, matrix.col(j).data(), static_cast<size_t>(matrix.rows()) * sizeof(float));
  }
}

void BinaryReader::ExpectAvailable(const char* what, uint64_t count, size_t size) const {
  if (count > (bytes_.size() - position_) / size) {
    Fail(std::string("truncated payload: ") + what + " claims " + std::to_string(count) + " values of " +
         std::to_string(size) + " bytes (only " + std::to_string(bytes_.size() - position_) + " bytes left)");
  }
}

Eigen::VectorXf BinaryReader::ReadFloatVector(const char* what) {
  const uint64_t count = ReadU64(what);
  ExpectAvailable(what, count, sizeof(float));
  Eigen::VectorXf value(static_cast<Eigen::Index>(count));
  Take(what, value.data(), static_cast<size_t>(count) * sizeof(float));
  return value;
}

void BinaryReader::ExpectEnd() {
  if (!at_end()) {
    Fail("corrupt payload: " + std::to_string(bytes_.size() - position_) + " unexpected bytes after the last field");
  }
}

void BinaryReader::Fail(const std::string& problem) const { throw std::runtime_error(context_ + ": " + problem); }

void BinaryReader::Take(const char* what, void* data, size_t size) {
  if (size > bytes_.size() - position_) {
    Fail(std::string("truncated payload: ") + what + " needs " + std::to_string(size) + " bytes (only " +
         std::to_string(bytes_.size() - position_) + " left)");
  }
  if (size > 0) std::memcpy(data, bytes_.data() + position_, size);
  position_ += size;
}

}  // namespace rcdpr::learning
