#include "experiments/reporting/closed_loop_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "systems/io/csv_file.h"
#include "tests/experiments/experiment_fixtures.h"
#include "tests/test_utilities/synthetic_closed_loop_log.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string WriteText(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + "closed_loop_log_" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

// The CSV text of the synthetic log, as WriteClosedLoopLog writes it.
std::string LogText(const std::string& name) {
  const std::string path = ::testing::TempDir() + "closed_loop_log_" + name + "_source.csv";
  WriteClosedLoopLog(path, test::SyntheticClosedLoopLog(5));
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

systems::VectorLog ReadLog(const std::string& path) {
  return ReadClosedLoopLog(path, test::ShippedExperimentConfig().cdpr);
}

TEST(ClosedLoopLog, ReadsBackWhatWasWrittenToTheLastBit) {
  const systems::VectorLog log = test::SyntheticClosedLoopLog(250);
  const std::string path = ::testing::TempDir() + "closed_loop_log_round_trip.csv";
  WriteClosedLoopLog(path, log);
  const systems::VectorLog read = ReadLog(path);
  ASSERT_EQ(read.num_samples(), 250);
  ASSERT_EQ(read.size(), log.size());
  EXPECT_EQ(read.sample_times(), log.sample_times());
  EXPECT_EQ(read.data(), log.data());
}

TEST(ClosedLoopLog, NamesTheFileAndLineOfMalformedLogs) {
  std::string text = LogText("malformed");
  const std::string header = text.substr(0, text.find('\n'));
  const std::string rows = text.substr(text.find('\n') + 1);
  std::string no_kappa = header;
  no_kappa.replace(no_kappa.find(",kappa"), 6, ",kapa");
  EXPECT_THAT([&] { ReadLog(WriteText("no_kappa", no_kappa + "\n" + rows)); },
              ThrowsMessage<std::runtime_error>(HasSubstr("closed_loop_log_no_kappa.csv:1: missing column 'kappa'")));
  std::string word = rows;
  word.replace(word.find(',', word.find('\n') + 1), 1, ",fast,");
  EXPECT_THAT([&] { ReadLog(WriteText("word", header + "\n" + word)); },
              ThrowsMessage<std::runtime_error>(HasSubstr("closed_loop_log_word.csv:3: expected 33 values, got 34")));
  std::string letter = rows;
  letter.replace(letter.find('\n') + 1, 4, "0.0x");
  EXPECT_THAT([&] { ReadLog(WriteText("letter", header + "\n" + letter)); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("closed_loop_log_letter.csv:3: column 'time': expected a finite number, got '0.0x")));
  EXPECT_THAT([&] { ReadLog(WriteText("empty", header + "\n")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("closed_loop_log_empty.csv: no header and data rows")));
  const std::string first_row = rows.substr(0, rows.find('\n') + 1);
  EXPECT_THAT([&] { ReadLog(WriteText("repeated", header + "\n" + rows + "\n" + first_row)); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("closed_loop_log_repeated.csv:8: time 0 s does not come after 0.04 s of line 6 "
                            "(times must increase)")));
  EXPECT_THAT([&] { ReadLog(WriteText("blank", "")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("closed_loop_log_blank.csv: no header and data rows")));
  EXPECT_THAT([&] { ReadLog(::testing::TempDir() + "closed_loop_log_nowhere.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("closed_loop_log_nowhere.csv: cannot open the CSV file")));
}

// Realised sliders and tensions stay within the robot's travel and limits (the loop clamps them):
// values outside are a log of another robot.
TEST(ClosedLoopLog, RejectsALogOfAnotherRobot) {
  systems::VectorLog log = test::SyntheticClosedLoopLog(3);
  systems::VectorLog far_slider(log.size());
  systems::VectorLog strong_tension(log.size());
  for (int k = 0; k < log.num_samples(); ++k) {
    Eigen::VectorXd value = log.data().col(k);
    if (k == 2) value[cdpr::ClosedLoop::LogRow("ls3")] = 0.6;
    far_slider.AddSample(log.sample_times()[k], value);
    value = log.data().col(k);
    if (k == 1) value[cdpr::ClosedLoop::LogRow("tau2")] = 2.5;
    strong_tension.AddSample(log.sample_times()[k], value);
  }
  const std::string slider_path = ::testing::TempDir() + "closed_loop_log_far_slider.csv";
  WriteClosedLoopLog(slider_path, far_slider);
  EXPECT_THAT([&] { ReadLog(slider_path); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  "closed_loop_log_far_slider.csv:4: column 'ls3': 0.6 m is outside the slider travel [0, 0.57] m of " +
                  test::ShippedExperimentConfig().cdpr.source + " (was the run made with another configuration?)")));
  const std::string tension_path = ::testing::TempDir() + "closed_loop_log_strong_tension.csv";
  WriteClosedLoopLog(tension_path, strong_tension);
  EXPECT_THAT([&] { ReadLog(tension_path); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("closed_loop_log_strong_tension.csv:3: column 'tau2': 2.5 N is outside the tension limits "
                            "[0.5, 2] N")));
}

}  // namespace
}  // namespace rcdpr::experiments
