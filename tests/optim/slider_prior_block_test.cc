#include "optim/slider_prior_block.h"

#include <cmath>

#include <gtest/gtest.h>

#include "diagrams/closed_loop.h"
#include "diagrams/episode_metrics.h"
#include "systems/analysis/simulator.h"
#include "systems/controllers/computed_torque_controller.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

TEST(SliderPriorBlock, HoldsThePriorOfTheDesiredPoseAndNeverThrows) {
  const systems::CdprModel model(test::DefaultConfig().robot);
  SliderPriorBlock block(model, PriorConfig{}, 0.05);
  systems::Simulator simulator(block);
  systems::Context& context = simulator.get_mutable_context();
  const Eigen::Vector3d pose(0.35, 0.45, 0.0);
  block.get_input_port(0).FixValue(&context, pose);
  simulator.AdvanceTo(0.01);  // the update at t = 0 (a cold solve)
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

// The metrics of one closed-loop run.
diagrams::EpisodeMetrics RunClosedLoop(const systems::CdprConfig& config, bool priors, std::uint64_t seed) {
  const systems::CdprModel model(config.robot);
  diagrams::ControllerBlocks blocks;
  const double period = config.simulation.control_period_s;
  if (priors) {
    blocks.slider = std::make_unique<SliderPriorBlock>(model, PriorConfig{}, period);
  } else {
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  }
  blocks.tension = std::make_unique<systems::ComputedTorqueController>(model, config.controller, period);
  const diagrams::ClosedLoop loop(config, std::move(blocks));
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  systems::Context& context = simulator.get_mutable_context();
  Eigen::Vector4d initial = Eigen::Vector4d::Zero();
  if (priors) {
    context.SetRandomSeed(seed);
    const Eigen::Vector3d start = loop.trajectory().DrawTrajectory(
        context.get_subcontext(0).get_random_seed()).Evaluate(0.0).pose;
    initial = InitialPointOptimizer(model, PriorConfig{}).Solve(start).sliders_m;
    const auto& block = static_cast<const SliderPriorBlock&>(*loop.slider_block());
    block.SetInitialSolution(&loop.diagram().GetMutableSubsystemContext(block, &context), initial);
  }
  loop.PrepareEpisode(&context, seed, initial);
  simulator.AdvanceTo(loop.GetDuration(context));
  return diagrams::CalcEpisodeMetrics(loop.GetLog(context));
}

TEST(SliderPriorBlock, PriorsRaiseManipulabilityAndTheWorstKappaInClosedLoop) {
  const systems::CdprConfig config = test::DefaultConfig();
  constexpr int kTrajectories = 12;  // the 100-trajectory figure is in the README (prior_bench)
  diagrams::EpisodeMetrics fixed, priors;
  for (int seed = 0; seed < kTrajectories; ++seed) {
    const auto f = RunClosedLoop(config, false, 1000 + seed);
    const auto p = RunClosedLoop(config, true, 1000 + seed);
    fixed.mean_kappa += f.mean_kappa / kTrajectories;
    priors.mean_kappa += p.mean_kappa / kTrajectories;
    fixed.min_kappa += f.min_kappa / kTrajectories;
    priors.min_kappa += p.min_kappa / kTrajectories;
    fixed.mean_lambda += f.mean_lambda / kTrajectories;
    priors.mean_lambda += p.mean_lambda / kTrajectories;
    fixed.feasible_share += f.feasible_share / kTrajectories;
    priors.feasible_share += p.feasible_share / kTrajectories;
  }
  std::printf("over %d trajectories, fixed vs priors: mean kappa %.3f vs %.3f, min kappa %.3f vs %.3f, mean lambda "
              "%.3f vs %.3f, feasible share %.3f vs %.3f\n",
              kTrajectories, fixed.mean_kappa, priors.mean_kappa, fixed.min_kappa, priors.min_kappa, fixed.mean_lambda,
              priors.mean_lambda, fixed.feasible_share, priors.feasible_share);
  // With equal weights the sliders buy mostly manipulability, and lift the worst kappa, while mean
  // kappa stays where the fixed robot has it (over 100 trajectories: 0.522 vs 0.524, see
  // examples/slider_prior_study). Wrench feasibility must not suffer.
  EXPECT_GT(priors.min_kappa, fixed.min_kappa + 0.02);
  EXPECT_GT(priors.mean_lambda, fixed.mean_lambda + 0.1);
  EXPECT_GE(priors.feasible_share, fixed.feasible_share);
}

}  // namespace
}  // namespace rcdpr::optim
