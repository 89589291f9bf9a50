#include "experiments/training/training_run.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "experiments/reporting/gnuplot.h"
#include "experiments/training/agent_training.h"
#include "experiments/training/training_setting.h"
#include "systems/io/atomic_file.h"

namespace rcdpr::experiments {

void ContinueTrainingRecord(const std::string& resume, const learning::CheckpointMetadata& stored,
                            const std::string& setting, TrainingRecord* record) {
  const auto recorded = stored.strings.find(kTrainingSettingKey);
  if (recorded == stored.strings.end()) {
    throw std::runtime_error(resume +
                             ": records no training setting (written before checkpoints did), so it "
                             "cannot be checked against this configuration; start a new run");
  }
  const std::string differences =
      DescribeSettingDifferences(ParseSettingFields(recorded->second), ParseSettingFields(setting));
  if (!differences.empty()) {
    throw std::runtime_error(resume + ": trained with another configuration (" + differences + ")");
  }
  try {
    record->RestoreFrom(stored);
  } catch (const std::exception& e) {
    throw std::runtime_error(resume + ": " + e.what());
  }
}

std::string CheckpointPath(const std::string& directory) {
  return (std::filesystem::path(directory) / "checkpoint.ckpt").string();
}

std::string PolicyPath(const std::string& directory) {
  return (std::filesystem::path(directory) / "policy.policy").string();
}

learning::CheckpointMetadata CheckpointMetadataOf(const learning::CheckpointMetadata& policy_metadata,
                                                  const std::string& setting, const TrainingRecord& record,
                                                  double elapsed_s) {
  learning::CheckpointMetadata metadata = policy_metadata;
  metadata.strings[kTrainingSettingKey] = setting;
  record.StoreIn(elapsed_s, &metadata);
  return metadata;
}

std::string EvaluationSummaryLines(const TrainingRecord& record, double wall_time_s) {
  std::ostringstream text;
  text << "wall_time_s: " << record.total_wall_time_s(wall_time_s)
       << "\nbest_evaluation_return: " << record.best_return() << "\nbest_evaluation_rmse_mm: " << record.best_rmse_mm()
       << "\nfinal_evaluation_return: " << record.last_evaluation_return()
       << "\nfinal_evaluation_rmse_mm: " << record.last_evaluation_rmse_mm()
       << "\nbest_evaluation_phi_rms_deg: " << record.best_phi_rms_deg()
       << "\nfinal_evaluation_phi_rms_deg: " << record.last_evaluation_phi_rms_deg() << "\n";
  return text.str();
}

void FinishTrainingFolder(const std::string& directory, const std::string& text, const std::string& title,
                          const std::function<void(const std::string& line)>& report) {
  systems::WriteFileAtomically((std::filesystem::path(directory) / "training.txt").string(), text, "rcdpr train");
  if (GnuplotAvailable()) {
    PlotLearningCurve(directory, title);
  } else {
    report("gnuplot not found: no learning_curve.png (install gnuplot-nox); the CSV files are complete");
  }
}

}  // namespace rcdpr::experiments
