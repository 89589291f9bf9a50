#include "experiments/controllers/controller_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"
#include "experiments/controllers/slider_swap.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// One reference of the shipped configuration and what a run on it needs.
class ControllerRunTest : public ::testing::Test {
 protected:
  ControllerRunTest()
      : config_(test::ShippedExperimentConfig()),
        initial_point_(cdpr::CdprModel(config_.cdpr.robot), config_.prior),
        probe_(MakeReferenceProbe(config_)),
        reference_(config_, probe_, 7, &initial_point_) {}

  const ExperimentConfig& config_;
  const ControllerRegistry registry_ = BuiltInControllers();
  optim::InitialPointOptimizer initial_point_;
  cdpr::ClosedLoop probe_;
  SharedReference reference_;
  TrainedActors no_actors_;
};

TEST(RunColumns, AreTheComparedMetricsThenTheComputeTime) {
  std::vector<std::string> expected;
  for (const auto& metric : cdpr::EpisodeMetricList()) {
    if (*metric.heading != '\0') expected.push_back(metric.name);
  }
  expected.push_back("compute_us_per_step");
  std::vector<std::string> names;
  for (const RunColumn& column : RunColumns()) names.push_back(column.name);
  EXPECT_EQ(names, expected);
  EXPECT_EQ(names.front(), "rmse_mm");
  ControllerRun run;
  run.metrics.mean_kappa = 0.25;
  run.compute_us_per_step = 3.5;
  EXPECT_EQ(RunColumns()[RunColumnIndex("mean_kappa")].value(run), 0.25);
  EXPECT_EQ(RunColumns()[RunColumnIndex("compute_us_per_step")].value(run), 3.5);
  EXPECT_THAT([] { RunColumnIndex("duration_s"); }, ThrowsMessage<std::invalid_argument>(HasSubstr("duration_s")));
}

TEST_F(ControllerRunTest, StartsTheSlidersWhereTheControllerSays) {
  ControllerSimulation zero(registry_.Get("computed-torque"), config_, no_actors_, &reference_);
  EXPECT_EQ(zero.initial_sliders(), Eigen::Vector4d::Zero());
  ControllerSimulation prior(registry_.Get("pi0"), config_, no_actors_, &reference_);
  EXPECT_EQ(prior.initial_sliders(), reference_.InitialSliders());
  EXPECT_GT(prior.initial_sliders().norm(), 0.01);  // the initial point moved them
  prior.Run();
  const auto& log = prior.log();
  const int ls1 = cdpr::ClosedLoop::LogRow("ls1");
  EXPECT_EQ(Eigen::Vector4d(log.data().col(0).segment<4>(ls1)), reference_.InitialSliders());
}

// The comparison plays the shared prior solve back; one simulation solves online. Same run, to
// the last bit, and only the played-back run is charged the solve's CPU time.
TEST_F(ControllerRunTest, SharedPriorsGiveTheOnlineBlocksRunExactly) {
  ControllerSimulationOptions online_options;
  online_options.play_back_shared_priors = false;
  ControllerSimulation online(registry_.Get("pi0"), config_, no_actors_, &reference_, online_options);
  ControllerSimulation shared(registry_.Get("pi0"), config_, no_actors_, &reference_);
  EXPECT_EQ(online.loop().slider_block()->get_name(), "slider_prior");
  online.Run();
  shared.Run();
  EXPECT_EQ(online.log().data(), shared.log().data());
  // Charged the whole solve over at most one update per control period.
  const double periods = std::ceil(reference_.duration_s() / config_.cdpr.simulation.control_period_s) + 1.0;
  EXPECT_GE(shared.Result().compute_us_per_step, 1e6 * reference_.Priors().solve_cpu_s / periods);
  EXPECT_EQ(online.Result().metrics.position_rmse_mm, shared.Result().metrics.position_rmse_mm);
}

// computed-torque with its sliders swapped for the priors is pi0, built another way.
TEST_F(ControllerRunTest, SwappingTheSlidersForThePriorsMakesPiZero) {
  ControllerSimulationOptions options;
  options.play_back_shared_priors = false;
  const ControllerDefinition swapped = WithSliders(registry_.Get("computed-torque"), SliderSwap::kPriors);
  EXPECT_TRUE(swapped.needs.slider_priors);
  EXPECT_EQ(swapped.needs.slider_start, SliderStart::kInitialPoint);
  ControllerSimulation a(swapped, config_, no_actors_, &reference_, options);
  ControllerSimulation b(registry_.Get("pi0"), config_, no_actors_, &reference_, options);
  a.Run();
  b.Run();
  EXPECT_EQ(a.log().data(), b.log().data());
  EXPECT_EQ(WithSliders(registry_.Get("pi0"), SliderSwap::kOwn).description, registry_.Get("pi0").description);
}

TEST_F(ControllerRunTest, RejectsControllersThatLeaveASlotEmpty) {
  const ControllerDefinition half{"half", "a tension block only", {}, [](const ControllerResources& r) {
                                    cdpr::ControllerBlocks blocks;
                                    blocks.tension = r.MakeComputedTorque();
                                    return blocks;
                                  }};
  EXPECT_THAT([&] { ControllerSimulation run(half, config_, no_actors_, &reference_); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("controller 'half' leaves the slider slot empty")));
  const TrainedActors actors =
      TrainedActors::Load(test::ShippedPolicies(), {&registry_.Get("pi2")}, test::ShippedExperimentConfig());
  EXPECT_THAT(
      [&] {
        ControllerSimulation run(WithSliders(registry_.Get("pi2"), SliderSwap::kFixed), config_, actors, &reference_);
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          "controller 'pi2' commands its sliders from one combined block: there is no slider slot to refill")));
}

// A user's controller: computed torque with the sliders parked at 0.1 m, from the library's blocks.
TEST_F(ControllerRunTest, RunsAUsersControllerAndMeasuresIt) {
  const ControllerDefinition parked{
      "parked", "computed torque, sliders at 0.1 m", {}, [](const ControllerResources& r) {
        cdpr::ControllerBlocks blocks;
        blocks.slider = r.MakeFixedSliders(Eigen::Vector4d::Constant(0.1));
        blocks.tension = r.MakeComputedTorque();
        return blocks;
      }};
  ControllerSimulation run(parked, config_, no_actors_, &reference_);
  run.Run();
  const ControllerRun result = run.Result();
  EXPECT_LT(result.metrics.position_rmse_mm, 5.0);  // it tracks (about 2.5 mm on this reference)
  EXPECT_EQ(result.metrics.feasible_share, 1.0);
  EXPECT_NEAR(result.metrics.duration_s, reference_.duration_s(), config_.cdpr.simulation.log_period_s);
  EXPECT_GT(result.compute_us_per_step, 0.0);
  const int ls3 = cdpr::ClosedLoop::LogRow("ls3");
  EXPECT_EQ(run.log().data()(ls3, run.log().num_samples() - 1), 0.1);
}

}  // namespace
}  // namespace rcdpr::experiments
