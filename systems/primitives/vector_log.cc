#include "systems/primitives/vector_log.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

VectorLog::VectorLog(int size, int reserve_samples) : size_(size) {
  if (size < 0) throw std::invalid_argument("VectorLog: size must be >= 0, got " + std::to_string(size));
  Reserve(reserve_samples);
}

VectorLog::VectorLog(const VectorLog& other) : size_(other.size_) {
  Reserve(other.reserved_samples_);
  times_.insert(times_.end(), other.times_.begin(), other.times_.end());
  values_.insert(values_.end(), other.values_.begin(), other.values_.end());
}

VectorLog& VectorLog::operator=(const VectorLog& other) {
  VectorLog copy(other);
  size_ = copy.size_;
  reserved_samples_ = copy.reserved_samples_;
  times_.swap(copy.times_);
  values_.swap(copy.values_);
  return *this;
}

void VectorLog::Reserve(int num_samples) {
  if (num_samples < 0) {
    throw std::invalid_argument("VectorLog: the samples to reserve must be >= 0, got " + std::to_string(num_samples));
  }
  reserved_samples_ = std::max(reserved_samples_, num_samples);
  times_.reserve(num_samples);
  values_.reserve(static_cast<std::size_t>(num_samples) * size_);
}

void VectorLog::Clear() {
  times_.clear();
  values_.clear();
}

void VectorLog::AddSample(double time_s, const Eigen::Ref<const Eigen::VectorXd>& value) {
  if (value.size() != size_) {
    throw std::invalid_argument("VectorLog::AddSample: the log holds vectors of size " + std::to_string(size_) +
                                ", got size " + std::to_string(value.size()));
  }
  times_.push_back(time_s);
  values_.insert(values_.end(), value.data(), value.data() + size_);
}

Eigen::Map<const Eigen::VectorXd> VectorLog::sample_times() const {
  return {times_.data(), static_cast<Eigen::Index>(times_.size())};
}

Eigen::Map<const Eigen::MatrixXd> VectorLog::data() const {
  return {values_.data(), size_, static_cast<Eigen::Index>(times_.size())};
}

}  // namespace rcdpr::systems
