#include "systems/primitives/pass_through.h"

#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(PassThrough, CopiesItsInputWithFeedthrough) {
  PassThrough system(3);
  EXPECT_EQ(system.num_input_ports(), 1);
  EXPECT_EQ(system.num_output_ports(), 1);
  EXPECT_EQ(system.num_continuous_states() + system.num_discrete_state_groups(), 0);
  EXPECT_TRUE(system.HasDirectFeedthrough(0, 0));
  auto context = system.CreateDefaultContext();
  system.get_input_port(0).FixValue(context.get(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*context), Eigen::Vector3d(1.0, 2.0, 3.0));
}

}  // namespace
}  // namespace rcdpr::systems
