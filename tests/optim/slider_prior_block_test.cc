#include "optim/slider_prior_block.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/analysis/simulator.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

TEST(SliderPriorBlock, HoldsThePriorOfTheDesiredPoseAndNeverThrows) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  SliderPriorBlock block(model, PriorConfig{}, 0.05);
  systems::Simulator simulator(block);
  systems::Context& context = simulator.get_mutable_context();
  const Eigen::Vector3d pose(0.35, 0.45, 0.0);
  block.get_input_port(0).FixValue(&context, pose);
  EXPECT_FALSE(block.GetHold(context).has_solution);
  simulator.AdvanceTo(0.01);  // the update at t = 0 (a cold solve)
  EXPECT_TRUE(block.GetHold(context).has_solution);
  const Eigen::Vector4d sliders = block.get_output_port(0).Eval(context);
  const SliderPrior expected = SliderPriorSolver(model, PriorConfig{}).SolveCold(pose);
  EXPECT_LT((sliders - expected.sliders_m).norm(), 1e-6);
  // A pose no solver can handle: the block keeps its sliders and counts the failure.
  block.get_input_port(0).FixValue(&context, Eigen::Vector3d::Constant(std::nan("")));
  EXPECT_NO_THROW(simulator.AdvanceTo(0.06));
  EXPECT_EQ(block.get_output_port(0).Eval(context), sliders);
  const SliderPriorBlock::Statistics statistics = block.GetStatistics(context);
  EXPECT_EQ(statistics.solves, 2);
  EXPECT_EQ(statistics.failures, 1);
}

TEST(SliderPriorBlock, AnInitialSolutionMakesTheFirstSolveWarmAndIsOutputAtOnce) {
  const cdpr::CdprModel model(test::DefaultConfig().robot);
  SliderPriorBlock block(model, PriorConfig{}, 0.05);
  auto context = block.CreateDefaultContext();
  const Eigen::Vector4d initial(0.01, -0.02, 0.03, 0.0);
  block.SetInitialSolution(context.get(), initial);
  const SliderPriorBlock::SliderHold hold = block.GetHold(*context);
  EXPECT_TRUE(hold.has_solution);
  EXPECT_EQ(hold.sliders_m, initial);
  EXPECT_EQ(block.get_output_port(0).Eval(*context), initial);  // the abstract state's change reached the cache
}

}  // namespace
}  // namespace rcdpr::optim
