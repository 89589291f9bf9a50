#include "systems/primitives/vector_log.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {

VectorLog::VectorLog(int size, int reserve_samples) : size_(size) {
  if (size < 0) throw std::invalid_argument("VectorLog: size must be >= 0, got " + std::to_string(size));
  Reserve(reserve_samples);
}

void VectorLog::Reserve(int num_samples) {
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
