#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "learning/binary_reader.h"
#include "learning/binary_writer.h"
#include "learning/random_generator.h"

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
// ring of transitions (observation, action, reward, next observation, not_done) in preallocated
// float matrices, one transition per column. When full, each new transition overwrites the oldest.
// Sampling is uniform with replacement over the stored transitions (as np.random.randint in the
// reference), from the buffer's own seeded generator, into a preallocated ReplayBatch; neither Add
// nor Sample allocates.
class ReplayBuffer {
 public:
  ReplayBuffer(int observation_size, int action_size, int capacity, uint64_t seed);

  int observation_size() const { return static_cast<int>(observations_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }
  int capacity() const { return static_cast<int>(observations_.cols()); }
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

  // Storage, one transition per column; columns [0, size()) are valid.
  const Eigen::MatrixXf& observations() const { return observations_; }
  const Eigen::MatrixXf& actions() const { return actions_; }
  const Eigen::MatrixXf& rewards() const { return rewards_; }
  const Eigen::MatrixXf& next_observations() const { return next_observations_; }
  const Eigen::MatrixXf& not_dones() const { return not_dones_; }
  const RandomGenerator& generator() const { return generator_; }

  // Writes sizes, ring position, generator state and the valid columns.
  void WriteTo(BinaryWriter* writer) const;
  // Restores a buffer written by WriteTo; fails with "wrong shape" unless observation size, action
  // size and capacity equal this buffer's.
  void ReadFrom(BinaryReader* reader);

 private:
  Eigen::MatrixXf observations_;
  Eigen::MatrixXf actions_;
  Eigen::MatrixXf rewards_;
  Eigen::MatrixXf next_observations_;
  Eigen::MatrixXf not_dones_;
  int size_ = 0;
  int next_index_ = 0;
  RandomGenerator generator_;
};

}  // namespace rcdpr::learning
