#include "optim/slider_prior_schedule.h"

#include <gtest/gtest.h>

#include <optional>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "optim/prior_episode.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/sequence_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::optim {
namespace {

// pi0 on one reference, its sliders from the online SliderPriorBlock or from a schedule computed
// ahead and played back: the two simulations must agree to the last bit.
TEST(SliderPriorSchedule, PlayedBackItGivesTheBlocksSimulationExactly) {
  const cdpr::CdprConfig config = test::DefaultConfig();
  const cdpr::CdprModel model(config.robot);
  const double period = config.simulation.control_period_s;
  const Eigen::Vector4d initial(0.1, 0.2, 0.3, 0.25);
  constexpr std::uint64_t kSeed = 7;

  // Runs the loop; returns its log, and the statistics of a SliderPriorBlock and the reference.
  struct Run {
    Eigen::MatrixXd log;
    double duration_s = 0.0;
    SliderPriorBlock::Statistics statistics;
    std::optional<cdpr::BezierTrajectory> reference;
  };
  auto run = [&](std::unique_ptr<systems::System> slider_block) {
    Run result;
    cdpr::ControllerBlocks blocks;
    blocks.slider = std::move(slider_block);
    blocks.tension = std::make_unique<cdpr::ComputedTorqueController>(model, config.controller, period);
    const cdpr::ClosedLoop loop(config, std::move(blocks));
    systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
    systems::Context& context = simulator.get_mutable_context();
    PrepareEpisode(loop, &context, kSeed, initial);
    result.reference = loop.trajectory().GetTrajectory(loop.diagram().GetSubsystemContext(loop.trajectory(), context));
    result.duration_s = loop.GetDuration(context);
    simulator.AdvanceTo(result.duration_s);
    if (const auto* block = dynamic_cast<const SliderPriorBlock*>(loop.slider_block())) {
      result.statistics = block->GetStatistics(loop.diagram().GetSubsystemContext(*block, context));
    }
    result.log = loop.GetLog(context).data();
    return result;
  };

  const Run online = run(std::make_unique<SliderPriorBlock>(model, PriorConfig{}, period));
  const SliderPriorSchedule schedule =
      ComputeSliderPriorSchedule(model, PriorConfig{}, *online.reference, period, online.duration_s, initial);
  EXPECT_EQ(schedule.statistics.solves, online.statistics.solves);
  EXPECT_EQ(schedule.statistics.global_searches, online.statistics.global_searches);
  EXPECT_EQ(schedule.statistics.failures, online.statistics.failures);
  EXPECT_GT(schedule.solve_cpu_s, 0.0);
  ASSERT_GT(schedule.sliders_m.size(), 50u);
  // The priors move the sliders: the comparison below is not between two constant signals.
  EXPECT_GT((schedule.sliders_m.front() - schedule.sliders_m.back()).norm(), 1e-3);

  const Run played_back =
      run(std::make_unique<systems::SequenceSource>("slider_command", schedule.sliders_m, period, initial));
  ASSERT_EQ(played_back.log.cols(), online.log.cols());
  EXPECT_EQ(played_back.log, online.log);
}

}  // namespace
}  // namespace rcdpr::optim
