#pragma once

#include <string>

namespace rcdpr::experiments {

// The output folder of one training run, held while the run writes to it: created if needed and
// locked (an exclusive flock on DIR/.rcdpr-train.lock, released when this object goes or the
// process ends), so that a second run on the same folder fails at once instead of racing it; and
// refused when it already holds a run (a checkpoint.ckpt, or without one any of a run's outputs:
// best.policy, policy.policy, learning_curve.csv, evaluations.csv, training.txt,
// learning_curve.png) that this run does not continue, unless `overwrite`. Throws
// std::runtime_error saying which, and how to go on.
class TrainingFolder {
 public:
  // `resume`: the checkpoint this run continues, empty for a fresh run.
  TrainingFolder(const std::string& directory, const std::string& resume, bool overwrite);
  ~TrainingFolder();
  TrainingFolder(const TrainingFolder&) = delete;
  TrainingFolder& operator=(const TrainingFolder&) = delete;

 private:
  void Release();

  int lock_fd_ = -1;
};

}  // namespace rcdpr::experiments
