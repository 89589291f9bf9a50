#pragma once

#include <string>

#include "learning/common/checkpoint.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {

// The written record of one training run, kept so that it survives a resume: the learning curve
// (learning_curve.csv: episode, env_steps, return, rmse_mm, steps, steps_per_s, wall_time_s), the
// evaluations on the held-out references (evaluations.csv: episodes, env_steps, mean_return,
// mean_rmse_mm, is_best, mean_discounted_return, mean_phi_rms_deg: the orientation error), the best
// and the last evaluation, and the wall
// time of all runs so far. It travels in the training checkpoint's metadata ("record.*"), so a run
// resumed from a checkpoint continues all of it exactly where the checkpoint left it.
class TrainingRecord {
 public:
  TrainingRecord();

  void AddEpisode(const learning::EpisodeReport& report, double rmse_mm);
  void AddEvaluation(const learning::EvaluationReport& report, double rmse_mm, double phi_rms_deg);
  // Writes learning_curve.csv and evaluations.csv into `directory`, atomically.
  void Write(const std::string& directory) const;

  // `wall_time_s`: this process's training time so far.
  void StoreIn(double wall_time_s, learning::CheckpointMetadata* metadata) const;
  // Continues the record stored in a checkpoint's metadata; a checkpoint written by another program
  // holds none, and the record then starts empty. Throws std::runtime_error when it is malformed.
  void RestoreFrom(const learning::CheckpointMetadata& metadata);

  double total_wall_time_s(double wall_time_s) const { return earlier_wall_time_s_ + wall_time_s; }
  double best_return() const { return best_return_; }
  double best_rmse_mm() const { return best_rmse_mm_; }
  double last_evaluation_return() const { return last_evaluation_return_; }
  double last_evaluation_rmse_mm() const { return last_evaluation_rmse_mm_; }
  double best_phi_rms_deg() const { return best_phi_rms_deg_; }
  double last_evaluation_phi_rms_deg() const { return last_evaluation_phi_rms_deg_; }

 private:
  systems::CsvWriter episodes_;
  systems::CsvWriter evaluations_;
  double earlier_wall_time_s_ = 0.0;
  double best_return_ = 0.0, best_rmse_mm_ = 0.0, last_evaluation_return_ = 0.0, last_evaluation_rmse_mm_ = 0.0;
  double best_phi_rms_deg_ = 0.0, last_evaluation_phi_rms_deg_ = 0.0;
};

}  // namespace rcdpr::experiments
