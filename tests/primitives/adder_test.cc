#include "systems/primitives/adder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(Adder, SumsAllInputsWithFeedthroughFromEach) {
  Adder adder(3, 2);
  ASSERT_EQ(adder.num_input_ports(), 3);
  EXPECT_EQ(adder.get_input_port(2).get_name(), "u2");
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(adder.HasDirectFeedthrough(i, 0));
  auto context = adder.CreateDefaultContext();
  for (int i = 0; i < 3; ++i) adder.get_input_port(i).FixValue(context.get(), Eigen::Vector2d(i, 10.0 * i));
  EXPECT_EQ(adder.get_output_port(0).Eval(*context), Eigen::Vector2d(3.0, 30.0));
  EXPECT_THAT([] { Adder none(0, 1); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("needs at least one input")));
}

}  // namespace
}  // namespace rcdpr::systems
