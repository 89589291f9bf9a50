#include "systems/primitives/demultiplexer.h"

#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(Demultiplexer, SplitsIntoConsecutivePieces) {
  Demultiplexer demux({2, 1});
  ASSERT_EQ(demux.num_output_ports(), 2);
  EXPECT_EQ(demux.get_input_port(0).size(), 3);
  EXPECT_TRUE(demux.HasDirectFeedthrough(0, 1));
  auto context = demux.CreateDefaultContext();
  demux.get_input_port(0).FixValue(context.get(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(demux.get_output_port(0).Eval(*context), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(demux.get_output_port(1).Eval(*context), Eigen::VectorXd::Constant(1, 3.0));
}

}  // namespace
}  // namespace rcdpr::systems
