#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"

namespace rcdpr::learning {

// Adam (Kingma and Ba 2015) on a flat float parameter vector, exactly PyTorch's torch.optim.Adam
// without weight decay, which the TD3 reference implementation uses for the actor and the critics:
//   m <- beta1 m + (1 - beta1) g,   v <- beta2 v + (1 - beta2) g^2,   t <- t + 1,
//   p <- p - (lr / (1 - beta1^t)) m / (sqrt(v) / sqrt(1 - beta2^t) + eps).
// State (m, v, t) is exposed for checkpoints.
class Adam {
 public:
  struct Options {
    double learning_rate = 1e-3;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
  };

  Adam(int num_parameters, const Options& options);

  const Options& options() const { return options_; }
  // For a schedule: the learning rate of the steps that follow (finite, > 0).
  void set_learning_rate(double learning_rate);
  int num_parameters() const { return static_cast<int>(m_.size()); }

  // One descent step on `parameters` along `gradient` (both num_parameters long).
  void Step(Eigen::Ref<Eigen::VectorXf> parameters, const Eigen::Ref<const Eigen::VectorXf>& gradient);

  const Eigen::VectorXf& first_moment() const { return m_; }
  const Eigen::VectorXf& second_moment() const { return v_; }
  int64_t step_count() const { return step_count_; }
  // Restores a state saved from first_moment(), second_moment() and step_count().
  void SetState(const Eigen::VectorXf& first_moment, const Eigen::VectorXf& second_moment, int64_t step_count);

  // Writes the options and the state.
  void WriteTo(BinaryWriter* writer) const;
  // Restores a state written by WriteTo; fails (naming `what`) if the size or options differ.
  void ReadFrom(BinaryReader* reader, const std::string& what);

 private:
  Options options_;
  Eigen::VectorXf m_;
  Eigen::VectorXf v_;
  int64_t step_count_ = 0;
};

}  // namespace rcdpr::learning
