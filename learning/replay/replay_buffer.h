#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/common/random_generator.h"

namespace rcdpr::learning {

// A minibatch of transitions, one per column, filled in place by ReplayBuffer::Sample.
struct ReplayBatch {
  ReplayBatch(int observation_size, int action_size, int batch_size);

  int batch_size() const { return static_cast<int>(observation.cols()); }

  Eigen::MatrixXf observation;       // observation_size x batch
  Eigen::MatrixXf action;            // action_size x batch
  Eigen::MatrixXf reward;            // 1 x batch
  Eigen::MatrixXf next_observation;  // observation_size x batch
  Eigen::MatrixXf not_done;          // 1 x batch: 0 after a true termination, else 1
};

// The TD3 experience replay memory (the reference implementation's ReplayBuffer): a fixed-capacity
// ring of transitions (observation, action, reward, next observation, not_done), one transition per
// column of one preallocated float matrix, laid out [observation; action; next observation;
// reward; not_done], so that sampling a transition touches one or two cache lines (a 1e6-capacity
// buffer does not fit in cache). When full, each new transition overwrites the oldest. Sampling is
// uniform with replacement over the stored transitions (as np.random.randint in the reference),
// from the buffer's own seeded generator, into a preallocated ReplayBatch; neither Add nor Sample
// allocates.
class ReplayBuffer {
 public:
  using ConstBlock = Eigen::Block<const Eigen::MatrixXf>;

  ReplayBuffer(int observation_size, int action_size, int capacity, uint64_t seed);

  int observation_size() const { return observation_size_; }
  int action_size() const { return action_size_; }
  int capacity() const { return static_cast<int>(storage_.cols()); }
  // Number of stored transitions, at most capacity().
  int size() const { return size_; }
  // Column the next Add writes.
  int next_index() const { return next_index_; }

  // Stores one transition. `terminated` is a true termination of the MDP (not_done = 0, the target
  // does not bootstrap); a time-limit truncation is not a termination and must pass false.
  void Add(const Eigen::Ref<const Eigen::VectorXf>& observation, const Eigen::Ref<const Eigen::VectorXf>& action,
           float reward, const Eigen::Ref<const Eigen::VectorXf>& next_observation, bool terminated);

  // Fills `batch` (any batch size, matching observation and action sizes) with uniformly drawn
  // stored transitions; requires size() > 0.
  void Sample(ReplayBatch* batch);

  // Views of the storage, one transition per column (capacity() columns); columns [0, size()) are
  // valid.
  ConstBlock observations() const { return storage_.middleRows(0, observation_size_); }
  ConstBlock actions() const { return storage_.middleRows(observation_size_, action_size_); }
  ConstBlock next_observations() const {
    return storage_.middleRows(observation_size_ + action_size_, observation_size_);
  }
  ConstBlock rewards() const { return storage_.middleRows(reward_row_, 1); }
  ConstBlock not_dones() const { return storage_.middleRows(reward_row_ + 1, 1); }
  const RandomGenerator& generator() const { return generator_; }

  // Writes sizes, ring position, generator state and the valid columns.
  void WriteTo(BinaryWriter* writer) const;
  // Restores a buffer written by WriteTo; fails with "wrong shape" unless observation size, action
  // size and capacity equal this buffer's.
  void ReadFrom(BinaryReader* reader);

 private:
  int observation_size_;
  int action_size_;
  int reward_row_;
  Eigen::MatrixXf storage_;
  int size_ = 0;
  int next_index_ = 0;
  RandomGenerator generator_;
};

}  // namespace rcdpr::learning
