#pragma once

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"
#include "learning/common/training_reports.h"

namespace rcdpr::learning {

// The best actor a trainer has evaluated (OffPolicyTrainer, DaggerTrainer): the parameters of the
// evaluation with the highest mean return so far (the first evaluation always counts), and that
// return. Checkpoints carry it as a flag, the return and the parameters.
class BestActor {
 public:
  // `parameters`: what parameters() returns before any evaluation (the current actor's).
  explicit BestActor(Eigen::VectorXf parameters) : parameters_(std::move(parameters)) {}

  // Keeps `parameters` and sets evaluation->is_best when its mean return is the best so far.
  void Offer(EvaluationReport* evaluation, const Eigen::VectorXf& parameters);

  bool has_best() const { return has_best_; }
  double best_return() const { return best_return_; }
  const Eigen::VectorXf& parameters() const { return parameters_; }

  void WriteTo(BinaryWriter* writer) const;
  // Restores what WriteTo wrote, for an actor of the current parameters' size.
  void ReadFrom(BinaryReader* reader);

 private:
  bool has_best_ = false;
  double best_return_ = 0.0;
  Eigen::VectorXf parameters_;
};

}  // namespace rcdpr::learning
