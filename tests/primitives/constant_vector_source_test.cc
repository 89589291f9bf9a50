#include "systems/primitives/constant_vector_source.h"

#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

TEST(ConstantVectorSource, OutputsItsParameterPerContext) {
  ConstantVectorSource source(Eigen::Vector2d(1.5, -2.0));
  EXPECT_EQ(source.num_input_ports(), 0);
  EXPECT_EQ(source.get_output_port(0).size(), 2);
  auto first = source.CreateDefaultContext();
  auto second = source.CreateDefaultContext();
  EXPECT_EQ(source.get_output_port(0).Eval(*first), Eigen::Vector2d(1.5, -2.0));
  second->SetNumericParameter(0, Eigen::Vector2d(7.0, 8.0));
  EXPECT_EQ(source.get_output_port(0).Eval(*second), Eigen::Vector2d(7.0, 8.0));
  EXPECT_EQ(source.get_output_port(0).Eval(*first), Eigen::Vector2d(1.5, -2.0));
}

}  // namespace
}  // namespace rcdpr::systems
