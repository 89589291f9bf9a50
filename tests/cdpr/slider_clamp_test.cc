#include "cdpr/blocks/slider_clamp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "systems/analysis/simulator.h"

namespace rcdpr::cdpr {
namespace {

constexpr double kPeriod = 1e-3, kSpeed = 0.05;

struct Clamp {
  SliderClamp clamp{kPeriod, -kSpeed, kSpeed, 0.0, 0.57};
  systems::Simulator simulator{clamp};
  Eigen::Vector4d realized() { return clamp.get_output_port(0).Eval(simulator.get_context()); }
  void Command(const Eigen::Vector4d& command) {
    clamp.get_input_port(0).FixValue(&simulator.get_mutable_context(), command);
  }
};

TEST(SliderClamp, MovesAtTheSpeedLimitTowardAFarCommand) {
  Clamp c;
  c.Command(Eigen::Vector4d(0.5, 0.5, 0.0, 0.2));
  c.simulator.AdvanceTo(0.1 + 0.5 * kPeriod);  // 101 updates, at t = 0 ... 0.1 s
  const double travelled = 101 * kSpeed * kPeriod;
  EXPECT_NEAR(c.realized()[0], travelled, 1e-12);
  EXPECT_NEAR(c.realized()[3], travelled, 1e-12);
  EXPECT_EQ(c.realized()[2], 0.0);
}

TEST(SliderClamp, ReachesANearCommandExactlyBelowTheLimit) {
  Clamp c;
  c.clamp.SetPositions(&c.simulator.get_mutable_context(), Eigen::Vector4d::Constant(0.3));
  c.Command(Eigen::Vector4d(0.3 + 0.4 * kSpeed * kPeriod, 0.3 - 0.9 * kSpeed * kPeriod, 0.3, 0.7));
  c.simulator.AdvanceTo(0.5 * kPeriod);  // one update
  EXPECT_DOUBLE_EQ(c.realized()[0], 0.3 + 0.4 * kSpeed * kPeriod);
  EXPECT_DOUBLE_EQ(c.realized()[1], 0.3 - 0.9 * kSpeed * kPeriod);
  EXPECT_DOUBLE_EQ(c.realized()[3], 0.3 + kSpeed * kPeriod);  // toward the end stop, at the limit
  c.simulator.AdvanceTo(20.0);
  EXPECT_DOUBLE_EQ(c.realized()[3], 0.57);  // held at the end of the rail
}

TEST(SliderClamp, FollowsTheHandFormulaOverAWholeTrajectory) {
  Clamp c;
  Eigen::Vector4d expected = Eigen::Vector4d::Zero();
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kPeriod;
    const Eigen::Vector4d command(0.3 + 0.2 * std::sin(3.0 * t), 0.1 * t, 0.57 * (k % 400 < 200), 0.25);
    c.Command(command);
    c.simulator.AdvanceTo(t + kPeriod);
    // Eq. (1) by hand.
    expected += (command - expected).cwiseMax(-kSpeed * kPeriod).cwiseMin(kSpeed * kPeriod);
    ASSERT_LT((c.realized() - expected).cwiseAbs().maxCoeff(), 1e-14) << "step " << k;
  }
}

TEST(SliderClamp, RejectsAPositiveMinimumSpeed) {
  EXPECT_THROW(SliderClamp(kPeriod, 0.01, kSpeed, 0.0, 0.57), std::invalid_argument);
}

}  // namespace
}  // namespace rcdpr::cdpr
