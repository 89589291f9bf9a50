#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace rcdpr::learning {

// Reads back what BinaryWriter wrote, checking every read against the bytes left. Every problem
// (running out of bytes, a count that does not match the object being restored) is thrown as a
// std::runtime_error prefixed with `context`, which names the caller and the file, e.g.
// "OffPolicyTrainer::LoadCheckpoint: file 'run/ckpt.bin': ...".
class BinaryReader {
 public:
  BinaryReader(std::string bytes, std::string context);

  // `what` names the value in error messages ("replay buffer size").
  uint32_t ReadU32(const char* what);
  uint64_t ReadU64(const char* what);
  int64_t ReadI64(const char* what);
  double ReadF64(const char* what);
  bool ReadBool(const char* what);
  std::string ReadString(const char* what);
  // Reads a float array written by WriteFloats, which must hold exactly `count` values.
  void ReadFloats(const char* what, float* data, int64_t count);
  // Reads a matrix written by WriteMatrix into `matrix`, which must already have its shape.
  void ReadMatrix(const char* what, Eigen::Ref<Eigen::MatrixXf> matrix);
  // A float vector of any length (written with WriteFloats).
  Eigen::VectorXf ReadFloatVector(const char* what);

  bool at_end() const { return position_ == bytes_.size(); }
  // Fails with "truncated payload" unless `count` values of `size` bytes each are left, so that a
  // count read from the file is bounded by the file before anything is allocated for it.
  void ExpectAvailable(const char* what, uint64_t count, size_t size) const;
  // Fails unless every byte has been consumed.
  void ExpectEnd();

  // Throws std::runtime_error(context + ": " + problem).
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  // A trivially copyable value as BinaryWriter wrote its bytes.
  template <typename T>
  T ReadScalar(const char* what) {
    T value{};
    Take(what, &value, sizeof(value));
    return value;
  }

  void Take(const char* what, void* data, size_t size);

  std::string bytes_;
  std::string context_;
  size_t position_ = 0;
};

}  // namespace rcdpr::learning
