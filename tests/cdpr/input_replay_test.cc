#include "systems/cdpr/input_replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(InputReplay, HoldsEachRowUntilTheNext) {
  Eigen::VectorXd times(3);
  times << 0.0, 0.1, 0.3;
  Eigen::MatrixXd commands(3, 8);
  for (int r = 0; r < 3; ++r) commands.row(r).setConstant(r + 1.0);
  commands(2, 7) = 9.0;
  InputReplay replay(times, commands);
  auto context = replay.CreateDefaultContext();
  for (const auto& [time, row] : std::vector<std::pair<double, int>>{{0.0, 0}, {0.099, 0}, {0.1, 1}, {0.2999, 1}, {0.3, 2}, {7.0, 2}}) {
    context->SetTime(time);
    EXPECT_EQ(replay.GetOutputPort("tension_command").Eval(*context), commands.row(row).head<4>().transpose()) << time;
    EXPECT_EQ(replay.GetOutputPort("slider_command").Eval(*context), commands.row(row).tail<4>().transpose()) << time;
  }
}

TEST(InputReplay, RejectsTimesThatDoNotIncrease) {
  Eigen::VectorXd times(2);
  times << 0.1, 0.1;
  EXPECT_THROW(InputReplay(times, Eigen::MatrixXd::Zero(2, 8)), std::invalid_argument);
  EXPECT_THROW(InputReplay(times.head(1), Eigen::MatrixXd::Zero(1, 7)), std::invalid_argument);
}

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kHeader = "t,tau1,tau2,tau3,tau4,ls1,ls2,ls3,ls4";

TEST(RecordedInputs, ReadsTheColumnsByNameWithTheirLines) {
  const RecordedInputs inputs = ParseRecordedInputs(
      "note,ls4,ls3,ls2,ls1,tau4,tau3,tau2,tau1,t\n7,8,7,6,5,4,3,2,1,0\n\n7,0,0,0,0.5,1,1,1,1,0.25\n", "in.csv");
  ASSERT_EQ(inputs.times_s.size(), 2);
  EXPECT_EQ(inputs.times_s[1], 0.25);
  EXPECT_EQ(Eigen::VectorXd(inputs.commands.row(0).transpose()),
            (Eigen::VectorXd(8) << 1, 2, 3, 4, 5, 6, 7, 8).finished());
  EXPECT_EQ(inputs.line_numbers, (std::vector<int>{2, 4}));
}

TEST(RecordedInputs, NamesTheFileLineOfEachProblem) {
  EXPECT_THAT([] { ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n0.1,1,1,1,1,0,0,0,0\n\n0.1,1,1,1,1,0,0,0,0\n", "a.csv"); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("a.csv:5: t = 0.1 s does not come after t = 0.1 s of line 3 (times must increase)")));
  EXPECT_THAT([] { ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n600.5,1,1,1,1,0,0,0,0\n", "b.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("b.csv:3: t = 600.5 s is beyond the longest replay, 600 s")));
  EXPECT_THAT([] { ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n", "c.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("c.csv: the inputs must reach a time t > 0 s")));
  EXPECT_THAT([] { ParseRecordedInputs("t,tau1\n0,1\n", "d.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("d.csv:1: missing column 'tau2'")));
  EXPECT_THAT([] { ReadRecordedInputs("/nonexistent.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent.csv: cannot open the CSV file")));
}

}  // namespace
}  // namespace rcdpr::systems
