#include "learning/replay/replay_buffer.h"

#include <stdexcept>
#include <string>

namespace rcdpr::learning {

ReplayBatch::ReplayBatch(int observation_size, int action_size, int batch_size)
    : observation(Eigen::MatrixXf::Zero(observation_size, batch_size)),
      action(Eigen::MatrixXf::Zero(action_size, batch_size)),
      reward(Eigen::MatrixXf::Zero(1, batch_size)),
      next_observation(Eigen::MatrixXf::Zero(observation_size, batch_size)),
      not_done(Eigen::MatrixXf::Zero(1, batch_size)) {
  if (observation_size <= 0 || action_size <= 0 || batch_size <= 0) {
    throw std::invalid_argument("ReplayBatch::ReplayBatch: sizes must be positive (got observation size " +
                                std::to_string(observation_size) + ", action size " + std::to_string(action_size) +
                                ", batch size " + std::to_string(batch_size) + ")");
  }
}

ReplayBuffer::ReplayBuffer(int observation_size, int action_size, int capacity, uint64_t seed)
    : observation_size_(observation_size),
      action_size_(action_size),
      reward_row_(2 * observation_size + action_size),
      generator_(seed) {
  if (observation_size <= 0 || action_size <= 0 || capacity <= 0) {
    throw std::invalid_argument("ReplayBuffer::ReplayBuffer: sizes must be positive (got observation size " +
                                std::to_string(observation_size) + ", action size " + std::to_string(action_size) +
                                ", capacity " + std::to_string(capacity) + ")");
  }
  storage_ = Eigen::MatrixXf::Zero(reward_row_ + 2, capacity);
}

void ReplayBuffer::Add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                       const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                       const Eigen::Ref<const Eigen::VectorXf>& next_observation, bool terminated) {
  if (observation.size() != observation_size_ || next_observation.size() != observation_size_ ||
      action.size() != action_size_) {
    throw std::invalid_argument(
        "ReplayBuffer::Add: expected observations of size " + std::to_string(observation_size_) +
        " and an action of size " + std::to_string(action_size_) + " (got " + std::to_string(observation.size()) +
        ", " + std::to_string(next_observation.size()) + " and " + std::to_string(action.size()) + ")");
  }
  auto column = storage_.col(next_index_);
  column.segment(0, observation_size_) = observation;
  column.segment(observation_size_, action_size_) = action;
  column.segment(observation_size_ + action_size_, observation_size_) = next_observation;
  column[reward_row_] = reward;
  column[reward_row_ + 1] = terminated ? 0.0f : 1.0f;
  next_index_ = (next_index_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

void ReplayBuffer::Sample(ReplayBatch* batch) {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::Sample: the buffer is empty (expected at least 1 transition)");
  if (batch->observation.rows() != observation_size_ || batch->action.rows() != action_size_) {
    throw std::invalid_argument("ReplayBuffer::Sample: batch has observation size " +
                                std::to_string(batch->observation.rows()) + " and action size " +
                                std::to_string(batch->action.rows()) + " (expected " +
                                std::to_string(observation_size_) + " and " + std::to_string(action_size_) + ")");
  }
  for (int j = 0; j < batch->batch_size(); ++j) {
    const auto i = static_cast<Eigen::Index>(generator_.UniformIndex(static_cast<uint32_t>(size_)));
    const auto column = storage_.col(i);
    batch->observation.col(j) = column.segment(0, observation_size_);
    batch->action.col(j) = column.segment(observation_size_, action_size_);
    batch->next_observation.col(j) = column.segment(observation_size_ + action_size_, observation_size_);
    batch->reward(0, j) = column[reward_row_];
    batch->not_done(0, j) = column[reward_row_ + 1];
  }
}

void ReplayBuffer::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(static_cast<uint64_t>(observation_size_));
  writer->WriteU64(static_cast<uint64_t>(action_size_));
  writer->WriteU64(static_cast<uint64_t>(capacity()));
  writer->WriteU64(static_cast<uint64_t>(size_));
  writer->WriteU64(static_cast<uint64_t>(next_index_));
  WriteRandomGenerator(generator_, writer);
  writer->WriteMatrix(storage_.leftCols(size_));
}

void ReplayBuffer::ReadFrom(BinaryReader* reader) {
  const uint64_t observation_size_read = reader->ReadU64("replay buffer observation size");
  const uint64_t action_size_read = reader->ReadU64("replay buffer action size");
  const uint64_t capacity_read = reader->ReadU64("replay buffer capacity");
  if (observation_size_read != static_cast<uint64_t>(observation_size_) ||
      action_size_read != static_cast<uint64_t>(action_size_) || capacity_read != static_cast<uint64_t>(capacity())) {
    reader->Fail("wrong shape: replay buffer has observation size " + std::to_string(observation_size_read) +
                 ", action size " + std::to_string(action_size_read) + ", capacity " + std::to_string(capacity_read) +
                 " (expected " + std::to_string(observation_size_) + ", " + std::to_string(action_size_) + ", " +
                 std::to_string(capacity()) + ")");
  }
  const uint64_t size = reader->ReadU64("replay buffer size");
  const uint64_t next_index = reader->ReadU64("replay buffer next index");
  const bool consistent =
      size <= capacity_read && next_index < capacity_read && (size == capacity_read || next_index == size);
  if (!consistent) {
    reader->Fail("corrupt payload: replay buffer size " + std::to_string(size) + " and next index " +
                 std::to_string(next_index) + " are inconsistent with capacity " + std::to_string(capacity_read));
  }
  ReadRandomGenerator(reader, "replay buffer generator", &generator_);
  size_ = static_cast<int>(size);
  next_index_ = static_cast<int>(next_index);
  reader->ReadMatrix("replay buffer transitions", storage_.leftCols(size_));
}

}  // namespace rcdpr::learning
