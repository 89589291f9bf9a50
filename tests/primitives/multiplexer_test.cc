#include "systems/primitives/multiplexer.h"

#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(Multiplexer, StacksInputsInOrder) {
  Multiplexer mux({1, 2});
  EXPECT_EQ(mux.get_output_port(0).size(), 3);
  EXPECT_TRUE(mux.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(mux.HasDirectFeedthrough(1, 0));
  auto context = mux.CreateDefaultContext();
  mux.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 9.0));
  mux.get_input_port(1).FixValue(context.get(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(mux.get_output_port(0).Eval(*context), Eigen::Vector3d(9.0, 1.0, 2.0));
}

}  // namespace
}  // namespace rcdpr::systems
