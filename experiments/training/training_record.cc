#include "experiments/training/training_record.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rcdpr::experiments {
namespace {

const std::vector<std::string> kEpisodeColumns = {"episode", "env_steps",   "return",     "rmse_mm",
                                                  "steps",   "steps_per_s", "wall_time_s"};
const std::vector<std::string> kEvaluationColumns = {
    "episodes", "env_steps", "mean_return", "mean_rmse_mm", "is_best", "mean_discounted_return", "mean_phi_rms_deg"};

}  // namespace

TrainingRecord::TrainingRecord() : episodes_(kEpisodeColumns), evaluations_(kEvaluationColumns) {}

void TrainingRecord::AddEpisode(const learning::EpisodeReport& r, double rmse_mm) {
  episodes_.AddRow({r.episode, r.env_steps, r.episode_return, rmse_mm, r.episode_steps, r.steps_per_second,
                    earlier_wall_time_s_ + r.wall_time_s});
}

void TrainingRecord::AddEvaluation(const learning::EvaluationReport& r, double rmse_mm, double phi_rms_deg) {
  evaluations_.AddRow({r.episodes_completed, r.env_steps, r.mean_return, rmse_mm, r.is_best ? 1 : 0,
                       r.mean_discounted_return, phi_rms_deg});
  last_evaluation_return_ = r.mean_return;
  last_evaluation_rmse_mm_ = rmse_mm;
  last_evaluation_phi_rms_deg_ = phi_rms_deg;
  if (r.is_best) {
    best_return_ = r.mean_return;
    best_rmse_mm_ = rmse_mm;
    best_phi_rms_deg_ = phi_rms_deg;
  }
}

void TrainingRecord::Write(const std::string& directory) const {
  episodes_.Write((std::filesystem::path(directory) / "learning_curve.csv").string());
  evaluations_.Write((std::filesystem::path(directory) / "evaluations.csv").string());
}

void TrainingRecord::StoreIn(double wall_time_s, learning::CheckpointMetadata* metadata) const {
  metadata->strings["record.episodes"] = episodes_.body();
  metadata->strings["record.evaluations"] = evaluations_.body();
  std::ostringstream numbers;
  numbers.precision(17);
  for (double value : {earlier_wall_time_s_ + wall_time_s, best_return_, best_rmse_mm_, last_evaluation_return_,
                       last_evaluation_rmse_mm_, best_phi_rms_deg_, last_evaluation_phi_rms_deg_}) {
    numbers << value << ' ';
  }
  metadata->strings["record.numbers"] = numbers.str();
}

void TrainingRecord::RestoreFrom(const learning::CheckpointMetadata& metadata) {
  const auto numbers = metadata.strings.find("record.numbers");
  if (numbers == metadata.strings.end()) return;
  const auto episodes = metadata.strings.find("record.episodes");
  const auto evaluations = metadata.strings.find("record.evaluations");
  if (episodes == metadata.strings.end() || evaluations == metadata.strings.end()) {
    throw std::runtime_error("the checkpoint's training record is malformed (rows missing)");
  }
  // Checkpoints of earlier versions have shorter evaluation rows (five columns before the
  // discounted return, six before the orientation error): what they did not record is nan.
  std::string evaluation_rows;
  std::istringstream old_rows(evaluations->second);
  for (std::string row; std::getline(old_rows, row);) {
    for (long cells = std::count(row.begin(), row.end(), ',') + 1; cells < static_cast<long>(kEvaluationColumns.size());
         ++cells) {
      row += ",nan";
    }
    evaluation_rows += row + "\n";
  }
  episodes_ = systems::CsvWriter(kEpisodeColumns, episodes->second);
  evaluations_ = systems::CsvWriter(kEvaluationColumns, evaluation_rows);
  std::istringstream in(numbers->second);
  in >> earlier_wall_time_s_ >> best_return_ >> best_rmse_mm_ >> last_evaluation_return_ >> last_evaluation_rmse_mm_;
  if (!in) throw std::runtime_error("the checkpoint's training record is malformed");
  // Not in the records of earlier versions.
  if (!(in >> best_phi_rms_deg_ >> last_evaluation_phi_rms_deg_)) {
    best_phi_rms_deg_ = last_evaluation_phi_rms_deg_ = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace rcdpr::experiments
