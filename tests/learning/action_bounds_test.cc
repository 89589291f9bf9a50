#include "learning/common/action_bounds.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Eigen::VectorXf Vector2(float a, float b) {
  Eigen::VectorXf v(2);
  v << a, b;
  return v;
}

TEST(ActionBounds, MapsUnitBoxOntoBoundsPerDimension) {
  const ActionBounds bounds(Vector2(-2.0f, 0.5f), Vector2(2.0f, 2.0f));
  EXPECT_EQ(bounds.center(), Vector2(0.0f, 1.25f));
  EXPECT_EQ(bounds.half_range(), Vector2(2.0f, 0.75f));
  Eigen::MatrixXf unit(2, 3);
  unit << -1.0f, 0.0f, 1.0f,  //
      -1.0f, 0.5f, 1.0f;
  Eigen::MatrixXf action(2, 3);
  bounds.ScaleFromUnit(unit, action);
  Eigen::MatrixXf expected(2, 3);
  expected << -2.0f, 0.0f, 2.0f,  //
      0.5f, 1.625f, 2.0f;
  EXPECT_EQ(action, expected);
}

TEST(ActionBounds, ClipsEachDimension) {
  const ActionBounds bounds(Vector2(-2.0f, 0.5f), Vector2(2.0f, 2.0f));
  Eigen::MatrixXf action(2, 2);
  action << -3.0f, 1.0f,  //
      0.7f, 9.0f;
  bounds.Clip(action);
  Eigen::MatrixXf expected(2, 2);
  expected << -2.0f, 1.0f,  //
      0.7f, 2.0f;
  EXPECT_EQ(action, expected);
}

TEST(ActionBounds, RejectsInvalidBounds) {
  EXPECT_THAT([] { ActionBounds(Vector2(0.0f, 1.0f), Vector2(1.0f, 1.0f)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("dimension 1 needs finite low < high")));
  EXPECT_THAT([] { ActionBounds(Vector2(0.0f, -std::numeric_limits<float>::infinity()), Vector2(1.0f, 1.0f)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("dimension 1 needs finite low < high")));
  EXPECT_THAT([] { ActionBounds(Eigen::VectorXf::Zero(1), Vector2(1.0f, 1.0f)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("equal size (got 1 and 2)")));
}

}  // namespace
}  // namespace rcdpr::learning
