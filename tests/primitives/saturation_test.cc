#include "systems/primitives/saturation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(Saturation, ClampsEachElement) {
  Saturation saturation(Eigen::Vector3d(-1.0, 0.0, 2.0), Eigen::Vector3d(1.0, 0.0, 5.0));
  EXPECT_TRUE(saturation.HasDirectFeedthrough(0, 0));
  auto context = saturation.CreateDefaultContext();
  saturation.get_input_port(0).FixValue(context.get(), Eigen::Vector3d(-3.0, 0.5, 3.0));
  EXPECT_EQ(saturation.get_output_port(0).Eval(*context), Eigen::Vector3d(-1.0, 0.0, 3.0));
}

TEST(Saturation, RejectsCrossedBounds) {
  EXPECT_THAT([] { Saturation s(Eigen::Vector2d(0.0, 2.0), Eigen::Vector2d(1.0, 1.0)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("element 1 needs lower <= upper, got 2.000000 and 1.000000")));
}

}  // namespace
}  // namespace rcdpr::systems
