#include "experiments/training/training_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

learning::EpisodeReport Episode(int index) {
  learning::EpisodeReport report;
  report.episode = index;
  report.env_steps = 10 * (index + 1);
  report.episode_steps = 10;
  report.episode_return = -1.5 * index;
  report.steps_per_second = 400.0;
  report.wall_time_s = 0.25 * (index + 1);
  return report;
}

learning::EvaluationReport Evaluation(int episodes, double mean_return, bool best) {
  learning::EvaluationReport report;
  report.episodes_completed = episodes;
  report.env_steps = 10 * episodes;
  report.mean_return = mean_return;
  report.mean_discounted_return = 0.5 * mean_return;
  report.is_best = best;
  return report;
}

TEST(TrainingRecord, WritesTheLearningCurveAndTheEvaluations) {
  TrainingRecord record;
  record.AddEpisode(Episode(0), 3.5);
  record.AddEpisode(Episode(1), 2.25);
  record.AddEvaluation(Evaluation(2, -4.0, true), 1.75, 3.5);
  record.AddEvaluation(Evaluation(3, -5.0, false), 2.0, 4.25);
  const std::filesystem::path directory = ::testing::TempDir() + "training_record";
  std::filesystem::create_directories(directory);
  record.Write(directory.string());
  EXPECT_EQ(ReadText(directory / "learning_curve.csv"),
            "episode,env_steps,return,rmse_mm,steps,steps_per_s,wall_time_s\n0,10,-0,3.5,10,400,0.25\n"
            "1,20,-1.5,2.25,10,400,0.5\n");
  EXPECT_EQ(ReadText(directory / "evaluations.csv"),
            "episodes,env_steps,mean_return,mean_rmse_mm,is_best,mean_discounted_return,mean_phi_rms_deg\n"
            "2,20,-4,1.75,1,-2,3.5\n3,30,-5,2,0,-2.5,4.25\n");
  EXPECT_EQ(record.best_return(), -4.0);
  EXPECT_EQ(record.best_rmse_mm(), 1.75);
  EXPECT_EQ(record.last_evaluation_rmse_mm(), 2.0);
}

// A resumed run continues the record exactly: rows, best and last evaluation, wall time.
TEST(TrainingRecord, SurvivesACheckpoint) {
  TrainingRecord first;
  first.AddEpisode(Episode(0), 3.5);
  first.AddEvaluation(Evaluation(1, -4.0, true), 1.75, 3.5);
  learning::CheckpointMetadata metadata;
  first.StoreIn(12.5, &metadata);
  TrainingRecord resumed;
  resumed.RestoreFrom(metadata);
  EXPECT_EQ(resumed.total_wall_time_s(1.0), 13.5);
  EXPECT_EQ(resumed.best_rmse_mm(), 1.75);
  resumed.AddEpisode(Episode(1), 2.25);
  first.AddEpisode(Episode(1), 2.25);
  // The wall time of the resumed episode counts the earlier run's.
  const std::filesystem::path a = ::testing::TempDir() + "record_a", b = ::testing::TempDir() + "record_b";
  std::filesystem::create_directories(a);
  std::filesystem::create_directories(b);
  first.Write(a.string());
  resumed.Write(b.string());
  EXPECT_THAT(ReadText(b / "learning_curve.csv"), HasSubstr("1,20,-1.5,2.25,10,400,13\n"));
  EXPECT_EQ(ReadText(a / "evaluations.csv"), ReadText(b / "evaluations.csv"));
}

TEST(TrainingRecord, ReadsTheRecordOfAnOlderCheckpoint) {
  learning::CheckpointMetadata metadata;
  metadata.strings["record.episodes"] = "0,10,-1,3.5,10,400,0.25\n";
  metadata.strings["record.evaluations"] = "1,10,-4,1.75,1\n";  // before the discounted return
  metadata.strings["record.numbers"] = "0.25 -4 1.75 -4 1.75 ";
  TrainingRecord record;
  record.RestoreFrom(metadata);
  const std::filesystem::path directory = ::testing::TempDir() + "record_old";
  std::filesystem::create_directories(directory);
  record.Write(directory.string());
  EXPECT_THAT(ReadText(directory / "evaluations.csv"), HasSubstr("\n1,10,-4,1.75,1,nan,nan\n"));
  EXPECT_TRUE(std::isnan(record.best_phi_rms_deg()));
  metadata.strings["record.numbers"] = "not numbers";
  EXPECT_THAT([&] { TrainingRecord().RestoreFrom(metadata); },
              ThrowsMessage<std::runtime_error>(HasSubstr("the checkpoint's training record is malformed")));
  // A checkpoint of another program has no record: it starts empty.
  EXPECT_NO_THROW(TrainingRecord().RestoreFrom(learning::CheckpointMetadata{}));
}

}  // namespace
}  // namespace rcdpr::experiments
