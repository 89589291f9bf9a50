#include "learning/replay_buffer.h"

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

ReplayBuffer::ReplayBuffer(int observation_size, int action_size, int capacity, uint64_t seed) : generator_(seed) {
  if (observation_size <= 0 || action_size <= 0 || capacity <= 0) {
    throw std::invalid_argument("ReplayBuffer::ReplayBuffer: sizes must be positive (got observation size " +
                                std::to_string(observation_size) + ", action size " + std::to_string(action_size) +
                                ", capacity " + std::to_string(capacity) + ")");
  }
  observations_ = Eigen::MatrixXf::Zero(observation_size, capacity);
  actions_ = Eigen::MatrixXf::Zero(action_size, capacity);
  rewards_ = Eigen::MatrixXf::Zero(1, capacity);
  next_observations_ = Eigen::MatrixXf::Zero(observation_size, capacity);
  not_dones_ = Eigen::MatrixXf::Zero(1, capacity);
}

void ReplayBuffer::Add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                       const Eigen::Ref<const Eigen::VectorXf>& action, float reward,
                       const Eigen::Ref<const Eigen::VectorXf>& next_observation, bool terminated) {
  if (observation.size() != observation_size() || next_observation.size() != observation_size() ||
      action.size() != action_size()) {
    throw std::invalid_argument("ReplayBuffer::Add: expected observations of size " +
                                std::to_string(observation_size()) + " and an action of size " +
                                std::to_string(action_size()) + " (got " + std::to_string(observation.size()) +
                                ", " + std::to_string(next_observation.size()) + " and " +
                                std::to_string(action.size()) + ")");
  }
  observations_.col(next_index_) = observation;
  actions_.col(next_index_) = action;
  rewards_(0, next_index_) = reward;
  next_observations_.col(next_index_) = next_observation;
  not_dones_(0, next_index_) = terminated ? 0.0f : 1.0f;
  next_index_ = (next_index_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

void ReplayBuffer::Sample(ReplayBatch* batch) {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::Sample: the buffer is empty (expected at least 1 transition)");
  if (batch->observation.rows() != observation_size() || batch->action.rows() != action_size()) {
    throw std::invalid_argument("ReplayBuffer::Sample: batch has observation size " +
                                std::to_string(batch->observation.rows()) + " and action size " +
                                std::to_string(batch->action.rows()) + " (expected " +
                                std::to_string(observation_size()) + " and " + std::to_string(action_size()) + ")");
  }
  for (int j = 0; j < batch->batch_size(); ++j) {
    const auto i = static_cast<Eigen::Index>(generator_.UniformIndex(static_cast<uint32_t>(size_)));
    batch->observation.col(j) = observations_.col(i);
    batch->action.col(j) = actions_.col(i);
    batch->reward(0, j) = rewards_(0, i);
    batch->next_observation.col(j) = next_observations_.col(i);
    batch->not_done(0, j) = not_dones_(0, i);
  }
}

void ReplayBuffer::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(static_cast<uint64_t>(observation_size()));
  writer->WriteU64(static_cast<uint64_t>(action_size()));
  writer->WriteU64(static_cast<uint64_t>(capacity()));
  writer->WriteU64(static_cast<uint64_t>(size_));
  writer->WriteU64(static_cast<uint64_t>(next_index_));
  generator_.WriteTo(writer);
  writer->WriteMatrix(observations_.leftCols(size_));
  writer->WriteMatrix(actions_.leftCols(size_));
  writer->WriteMatrix(rewards_.leftCols(size_));
  writer->WriteMatrix(next_observations_.leftCols(size_));
  writer->WriteMatrix(not_dones_.leftCols(size_));
}

void ReplayBuffer::ReadFrom(BinaryReader* reader) {
  const uint64_t observation_size_read = reader->ReadU64("replay buffer observation size");
  const uint64_t action_size_read = reader->ReadU64("replay buffer action size");
  const uint64_t capacity_read = reader->ReadU64("replay buffer capacity");
  if (observation_size_read != static_cast<uint64_t>(observation_size()) ||
      action_size_read != static_cast<uint64_t>(action_size()) || capacity_read != static_cast<uint64_t>(capacity())) {
    reader->Fail("wrong shape: replay buffer has observation size " + std::to_string(observation_size_read) +
                 ", action size " + std::to_string(action_size_read) + ", capacity " + std::to_string(capacity_read) +
                 " (expected " + std::to_string(observation_size()) + ", " + std::to_string(action_size()) + ", " +
                 std::to_string(capacity()) + ")");
  }
  const uint64_t size = reader->ReadU64("replay buffer size");
  const uint64_t next_index = reader->ReadU64("replay buffer next index");
  const bool consistent = size <= capacity_read && next_index < capacity_read &&
                          (size == capacity_read || next_index == size);
  if (!consistent) {
    reader->Fail("corrupt payload: replay buffer size " + std::to_string(size) + " and next index " +
                 std::to_string(next_index) + " are inconsistent with capacity " + std::to_string(capacity_read));
  }
  generator_.ReadFrom(reader, "replay buffer generator");
  size_ = static_cast<int>(size);
  next_index_ = static_cast<int>(next_index);
  reader->ReadMatrix("replay buffer observations", observations_.leftCols(size_));
  reader->ReadMatrix("replay buffer actions", actions_.leftCols(size_));
  reader->ReadMatrix("replay buffer rewards", rewards_.leftCols(size_));
  reader->ReadMatrix("replay buffer next observations", next_observations_.leftCols(size_));
  reader->ReadMatrix("replay buffer not-done flags", not_dones_.leftCols(size_));
}

}  // namespace rcdpr::learning
