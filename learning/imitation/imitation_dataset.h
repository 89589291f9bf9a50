#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"

namespace rcdpr::learning {

// DAgger's aggregated dataset: (observation, teacher action, loss metric W) per visited state, in
// float32 columns, up to `capacity` samples; past it the oldest are overwritten (a ring). Sample
// order is the order of collection modulo the ring, so that a checkpoint restores it exactly.
class ImitationDataset {
 public:
  ImitationDataset(int observation_size, int action_size, int capacity);

  int observation_size() const { return static_cast<int>(observations_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }
  int capacity() const { return static_cast<int>(observations_.cols()); }
  int size() const { return size_; }
  int64_t samples_added() const { return samples_added_; }

  // Adds one sample; `metric` is action_size x action_size.
  void Add(const Eigen::Ref<const Eigen::VectorXd>& observation, const Eigen::Ref<const Eigen::VectorXd>& action,
           const Eigen::Ref<const Eigen::MatrixXd>& metric);

  // Sample i < size(): observation and teacher action columns, and the metric's action_size^2
  // entries (column-major).
  Eigen::Ref<const Eigen::VectorXf> observation(int i) const { return observations_.col(i); }
  Eigen::Ref<const Eigen::VectorXf> action(int i) const { return actions_.col(i); }
  Eigen::Map<const Eigen::MatrixXf> metric(int i) const {
    return {metrics_.col(i).data(), action_size(), action_size()};
  }

  void WriteTo(BinaryWriter* writer) const;
  // Restores a dataset written by WriteTo; fails ("wrong shape") unless its sizes and capacity
  // equal this one's.
  void ReadFrom(BinaryReader* reader);

 private:
  Eigen::MatrixXf observations_;
  Eigen::MatrixXf actions_;
  Eigen::MatrixXf metrics_;
  int size_ = 0;
  int next_ = 0;
  int64_t samples_added_ = 0;
};

}  // namespace rcdpr::learning
