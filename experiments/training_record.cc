#include "experiments/training_record.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace rcdpr::experiments {
namespace {

const std::vector<std::string> kEpisodeColumns = {"episode", "env_steps",   "return",     "rmse_mm",
                                                  "steps",   "steps_per_s", "wall_time_s"};
const std::vector<std::string> kEvaluationColumns = {"episodes",     "env_steps", "mean_return",
                                                     "mean_rmse_mm", "is_best",   "mean_discounted_return"};

}  // namespace

TrainingRecord::TrainingRecord() : episodes_(kEpisodeColumns), evaluations_(kEvaluationColumns) {}

void TrainingRecord::AddEpisode(const learning::EpisodeReport& r, double rmse_mm) {
  episodes_.AddRow({r.episode, r.env_steps, r.episode_return, rmse_mm, r.episode_steps, r.steps_per_second,
                    earlier_wall_time_s_ + r.wall_time_s});
}

void TrainingRecord::AddEvaluation(const learning::EvaluationReport& r, double rmse_mm) {
  evaluations_.AddRow(
      {r.episodes_completed, r.env_steps, r.mean_return, rmse_mm, r.is_best ? 1 : 0, r.mean_discounted_return});
  last_evaluation_return_ = r.mean_return;
  last_evaluation_rmse_mm_ = rmse_mm;
  if (r.is_best) {
    best_return_ = r.mean_return;
    best_rmse_mm_ = rmse_mm;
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
                       last_evaluation_rmse_mm_}) {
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
  // Checkpoints written before the evaluations carried the discounted return have rows of five
  // columns: it was not recorded, so it is nan there.
  std::string evaluation_rows = evaluations->second;
  const std::string first_row = evaluation_rows.substr(0, evaluation_rows.find('\n'));
  if (!first_row.empty() &&
      std::count(first_row.begin(), first_row.end(), ',') + 1 < static_cast<long>(kEvaluationColumns.size())) {
    std::istringstream old_rows(evaluation_rows);
    std::string row;
    evaluation_rows.clear();
    while (std::getline(old_rows, row)) evaluation_rows += row + ",nan\n";
  }
  episodes_ = systems::CsvWriter(kEpisodeColumns, episodes->second);
  evaluations_ = systems::CsvWriter(kEvaluationColumns, evaluation_rows);
  std::istringstream in(numbers->second);
  in >> earlier_wall_time_s_ >> best_return_ >> best_rmse_mm_ >> last_evaluation_return_ >> last_evaluation_rmse_mm_;
  if (!in) throw std::runtime_error("the checkpoint's training record is malformed");
}

}  // namespace rcdpr::experiments
