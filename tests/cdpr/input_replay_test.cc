#include "systems/cdpr/input_replay.h"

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

}  // namespace
}  // namespace rcdpr::systems
