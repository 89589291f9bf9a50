#include "systems/primitives/zero_order_hold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"

namespace rcdpr::systems {
namespace {

TEST(ZeroOrderHold, HasStateAndNoFeedthrough) {
  ZeroOrderHold hold(0.1, Eigen::Vector2d(4.0, 5.0));
  EXPECT_EQ(hold.num_discrete_state_groups(), 1);
  EXPECT_FALSE(hold.HasDirectFeedthrough(0, 0));
  auto context = hold.CreateDefaultContext();
  EXPECT_EQ(hold.get_output_port(0).Eval(*context), Eigen::Vector2d(4.0, 5.0));
}

TEST(ZeroOrderHold, HoldsBetweenSamples) {
  ZeroOrderHold hold(0.1, 1, 0.05);
  Simulator simulator(hold);
  Context& context = simulator.get_mutable_context();
  hold.get_input_port(0).FixValue(&context, Eigen::VectorXd::Constant(1, 1.0));
  simulator.AdvanceTo(0.05);  // the first sample is at the offset, not yet taken
  EXPECT_EQ(hold.get_output_port(0).Eval(context)[0], 0.0);
  simulator.AdvanceTo(0.1);
  EXPECT_EQ(hold.get_output_port(0).Eval(context)[0], 1.0);
  hold.get_input_port(0).FixValue(&context, Eigen::VectorXd::Constant(1, 2.0));
  simulator.AdvanceTo(0.149);
  EXPECT_EQ(hold.get_output_port(0).Eval(context)[0], 1.0);
  simulator.AdvanceTo(0.151);
  EXPECT_EQ(hold.get_output_port(0).Eval(context)[0], 2.0);
}

TEST(ZeroOrderHold, RejectsANegativeSize) {
  EXPECT_THAT([] { ZeroOrderHold hold(0.1, -2); }, ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                                                       "ZeroOrderHold: size must be >= 0, got -2")));
}

}  // namespace
}  // namespace rcdpr::systems
