#include "learning/imitation/imitation_dataset.h"

#include <stdexcept>
#include <string>

namespace rcdpr::learning {

ImitationDataset::ImitationDataset(int observation_size, int action_size, int capacity) {
  if (observation_size < 1 || action_size < 1 || capacity < 1) {
    throw std::invalid_argument("ImitationDataset: sizes and capacity must be >= 1");
  }
  observations_ = Eigen::MatrixXf::Zero(observation_size, capacity);
  actions_ = Eigen::MatrixXf::Zero(action_size, capacity);
  metrics_ = Eigen::MatrixXf::Zero(action_size * action_size, capacity);
}

void ImitationDataset::Add(const Eigen::Ref<const Eigen::VectorXd>& observation,
                           const Eigen::Ref<const Eigen::VectorXd>& action,
                           const Eigen::Ref<const Eigen::MatrixXd>& metric) {
  if (observation.size() != observation_size() || action.size() != action_size() || metric.rows() != action_size() ||
      metric.cols() != action_size()) {
    throw std::invalid_argument("ImitationDataset::Add: expected an observation of size " +
                                std::to_string(observation_size()) + ", an action of size " +
                                std::to_string(action_size()) + " and a square metric of that size");
  }
  observations_.col(next_) = observation.cast<float>();
  actions_.col(next_) = action.cast<float>();
  Eigen::Map<Eigen::MatrixXf>(metrics_.col(next_).data(), action_size(), action_size()) = metric.cast<float>();
  next_ = (next_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
  ++samples_added_;
}

void ImitationDataset::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(static_cast<uint64_t>(observation_size()));
  writer->WriteU64(static_cast<uint64_t>(action_size()));
  writer->WriteU64(static_cast<uint64_t>(capacity()));
  writer->WriteU64(static_cast<uint64_t>(size_));
  writer->WriteU64(static_cast<uint64_t>(next_));
  writer->WriteI64(samples_added_);
  writer->WriteFloats(observations_.data(), observations_.rows() * size_);
  writer->WriteFloats(actions_.data(), actions_.rows() * size_);
  writer->WriteFloats(metrics_.data(), metrics_.rows() * size_);
}

void ImitationDataset::ReadFrom(BinaryReader* reader) {
  const uint64_t observation_size = reader->ReadU64("dataset observation size");
  const uint64_t action_size = reader->ReadU64("dataset action size");
  const uint64_t capacity = reader->ReadU64("dataset capacity");
  if (observation_size != static_cast<uint64_t>(this->observation_size()) ||
      action_size != static_cast<uint64_t>(this->action_size()) ||
      capacity != static_cast<uint64_t>(this->capacity())) {
    reader->Fail("wrong shape: the dataset holds observations of size " + std::to_string(observation_size) +
                 " and actions of size " + std::to_string(action_size) + " in a capacity of " +
                 std::to_string(capacity) + " (expected " + std::to_string(this->observation_size()) + ", " +
                 std::to_string(this->action_size()) + " and " + std::to_string(this->capacity()) + ")");
  }
  const uint64_t size = reader->ReadU64("dataset size");
  const uint64_t next = reader->ReadU64("dataset next index");
  const int64_t added = reader->ReadI64("dataset samples added");
  if (size > capacity || next >= capacity || added < static_cast<int64_t>(size) || (size < capacity && next != size)) {
    reader->Fail("corrupt payload: inconsistent dataset counters");
  }
  reader->ReadFloats("dataset observations", observations_.data(), observations_.rows() * static_cast<int64_t>(size));
  reader->ReadFloats("dataset actions", actions_.data(), actions_.rows() * static_cast<int64_t>(size));
  reader->ReadFloats("dataset metrics", metrics_.data(), metrics_.rows() * static_cast<int64_t>(size));
  size_ = static_cast<int>(size);
  next_ = static_cast<int>(next);
  samples_added_ = added;
}

}  // namespace rcdpr::learning
