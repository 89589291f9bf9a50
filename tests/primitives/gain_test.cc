#include "systems/primitives/gain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(Gain, ScalesElementWise) {
  Gain scalar(2.0, 3);
  Gain vector(Eigen::Vector3d(1.0, -1.0, 0.5));
  EXPECT_TRUE(scalar.HasDirectFeedthrough(0, 0));
  auto context = scalar.CreateDefaultContext();
  scalar.get_input_port(0).FixValue(context.get(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(scalar.get_output_port(0).Eval(*context), Eigen::Vector3d(2.0, 4.0, 6.0));
  auto vector_context = vector.CreateDefaultContext();
  vector.get_input_port(0).FixValue(vector_context.get(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(vector.get_output_port(0).Eval(*vector_context), Eigen::Vector3d(1.0, -2.0, 1.5));
}

// A negative size named, not std::bad_alloc from the vector of gains made first.
TEST(Gain, RejectsANegativeSize) {
  EXPECT_THAT([] { Gain gain(2.0, -1); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("Gain: size must be >= 0, got -1")));
}

}  // namespace
}  // namespace rcdpr::systems
