#pragma once

#include <functional>
#include <string>

#include "experiments/training/training_record.h"
#include "learning/common/checkpoint.h"

namespace rcdpr::experiments {

// What every run of rcdpr train does alike with its checkpoint, record and folder, whichever
// trainer it runs (TD3's TrainAgent, DAgger's TrainImitation).

// After the trainer loaded the checkpoint `resume` (its metadata `stored`): throws
// std::runtime_error naming `resume` unless it records `setting` (FormatSettingFields), naming
// each field that differs, then continues the checkpoint's record into `record`.
void ContinueTrainingRecord(const std::string& resume, const learning::CheckpointMetadata& stored,
                            const std::string& setting, TrainingRecord* record);

// Writes the run's checkpoint.ckpt (the policies' metadata with the setting and the record),
// policy.policy (the current actor) and the record's CSV files into `directory`. `Trainer` has
// SaveCheckpoint(path, metadata) and MakePolicy(metadata).
template <class Trainer>
void SaveTrainingRun(const Trainer& trainer, const std::string& directory,
                     const learning::CheckpointMetadata& policy_metadata, const std::string& setting,
                     const TrainingRecord& record, double elapsed_s);

// The lines of training.txt after the run's own: the wall time of all its sessions and the best
// and final held-out evaluations.
std::string EvaluationSummaryLines(const TrainingRecord& record, double wall_time_s);

// Writes training.txt (`text`) and learning_curve.png (titled `title`, with gnuplot; else says so
// through `report`) into `directory`.
void FinishTrainingFolder(const std::string& directory, const std::string& text, const std::string& title,
                          const std::function<void(const std::string& line)>& report);

// The checkpoint's path in a run's folder, and its metadata (SaveTrainingRun's).
std::string CheckpointPath(const std::string& directory);
std::string PolicyPath(const std::string& directory);
learning::CheckpointMetadata CheckpointMetadataOf(const learning::CheckpointMetadata& policy_metadata,
                                                  const std::string& setting, const TrainingRecord& record,
                                                  double elapsed_s);

template <class Trainer>
void SaveTrainingRun(const Trainer& trainer, const std::string& directory,
                     const learning::CheckpointMetadata& policy_metadata, const std::string& setting,
                     const TrainingRecord& record, double elapsed_s) {
  trainer.SaveCheckpoint(CheckpointPath(directory), CheckpointMetadataOf(policy_metadata, setting, record, elapsed_s));
  trainer.MakePolicy(policy_metadata).Save(PolicyPath(directory));
  record.Write(directory);
}

}  // namespace rcdpr::experiments
