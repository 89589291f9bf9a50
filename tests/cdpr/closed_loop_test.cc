#include "cdpr/closed_loop/closed_loop.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/pass_through.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A slider block with a properly named output and nothing else.
class ParkedSliders final : public systems::LeafSystem {
 public:
  ParkedSliders() : LeafSystem("parked") {
    DeclareVectorOutputPort(
        "slider_command", 4, [](const systems::Context&, Eigen::Ref<Eigen::VectorXd> y) { y.setZero(); },
        systems::Prerequisites::Nothing());
  }
};

ControllerBlocks ComputedTorqueWithFixedSliders(const CdprConfig& config) {
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<ComputedTorqueController>(CdprModel(config.robot), config.controller,
                                                              config.simulation.control_period_s);
  return blocks;
}

double PositionRmseMm(const systems::VectorLog& log) {
  const Eigen::Map<const Eigen::MatrixXd> data = log.data();
  const Eigen::MatrixXd error =
      data.middleRows(ClosedLoop::LogRow("x_d"), 2) - data.middleRows(ClosedLoop::LogRow("x"), 2);
  return 1e3 * std::sqrt(error.colwise().squaredNorm().mean());
}

TEST(ClosedLoop, ComputedTorqueTracksUnderHalfAMillimetreWithoutNoise) {
  const CdprConfig config = test::DefaultConfig();
  ClosedLoopOptions options;
  options.measurement_noise = false;
  ClosedLoop loop(config, ComputedTorqueWithFixedSliders(config), options);
  for (std::uint64_t seed : {1, 2, 3}) {
    systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
    loop.PrepareEpisode(&simulator.get_mutable_context(), seed, Eigen::Vector4d::Zero());
    const double duration = loop.GetDuration(simulator.get_context());
    EXPECT_GT(duration, 3.0);
    simulator.AdvanceTo(duration);
    const systems::VectorLog& log = loop.GetLog(simulator.get_context());
    EXPECT_EQ(log.size(), static_cast<int>(ClosedLoop::LogColumnNames().size()));
    EXPECT_LT(PositionRmseMm(log), 0.5) << "seed " << seed;
    EXPECT_GT(log.data().row(ClosedLoop::LogRow("kappa")).minCoeff(), 0.0) << "kappa stays positive";
  }
}

// The slider clamp of eq. (1) runs at the dynamics period dt_d = 1 ms, not at the control period:
// commanded far away, every slider moves at its speed limit (0.05 m/s) smoothly, 0.5 mm in each
// 10 ms log period, where a clamp at the 50 ms control period would jump 2.5 mm every fifth.
TEST(ClosedLoop, SlidersMoveAtTheirSpeedLimitEveryDynamicsStep) {
  const CdprConfig config = test::DefaultConfig();
  ControllerBlocks blocks = ComputedTorqueWithFixedSliders(config);
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.3));
  ClosedLoopOptions options;
  options.measurement_noise = false;
  ClosedLoop loop(config, std::move(blocks), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), 1, Eigen::Vector4d::Zero());
  simulator.AdvanceTo(0.2);
  const systems::VectorLog& log = loop.GetLog(simulator.get_context());
  const double step_m = config.robot.slider_speed_limit_m_per_s * config.simulation.log_period_s;
  ASSERT_DOUBLE_EQ(step_m, 0.0005);
  ASSERT_GE(log.num_samples(), 15);
  for (int k = 1; k < log.num_samples(); ++k) {
    for (int i = 0; i < 4; ++i) {
      const int row = ClosedLoop::LogRow("ls" + std::to_string(i + 1));
      EXPECT_NEAR(log.data()(row, k) - log.data()(row, k - 1), step_m, 1e-12) << "slider " << i << ", sample " << k;
    }
  }
}

TEST(ClosedLoop, LogRowsAreFoundByNameAndUnknownNamesRejected) {
  const auto& names = ClosedLoop::LogColumnNames();
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(ClosedLoop::LogRow(names[i]), static_cast<int>(i));
  EXPECT_THROW(ClosedLoop::LogRow("tau5"), std::invalid_argument);
}

TEST(ClosedLoop, EmptySlotsBecomeDiagramInputs) {
  const CdprConfig config = test::DefaultConfig();
  ControllerBlocks sliders_only;
  sliders_only.slider = std::make_unique<ParkedSliders>();
  EXPECT_EQ(ClosedLoop(config, std::move(sliders_only)).diagram().GetInputPort("tension_command").size(), 4);
  ClosedLoop loop(config, ControllerBlocks{});
  EXPECT_EQ(loop.diagram().GetInputPort("slider_command").size(), 4);
  EXPECT_EQ(loop.diagram().GetInputPort("tension_command").size(), 4);
  EXPECT_EQ(loop.diagram().GetOutputPort("measured_pose").size(), 3);
  EXPECT_EQ(loop.diagram().GetOutputPort("pose_quality").size(), 2);
}

TEST(ClosedLoop, SwappingABlockWithWrongSizesGivesTheBuildersError) {
  const CdprConfig config = test::DefaultConfig();
  ControllerBlocks blocks = ComputedTorqueWithFixedSliders(config);
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector3d::Zero());
  EXPECT_THAT([&] { ClosedLoop loop(config, std::move(blocks)); },
              ThrowsMessage<std::logic_error>(
                  HasSubstr("mismatched sizes connecting output port 'y' (size 3) of system 'constant' to input port "
                            "'commanded' (size 4) of system 'slider_clamp'")));
}

TEST(ClosedLoop, RejectsBlocksWithUnknownInputsOrMissingOutputs) {
  const CdprConfig config = test::DefaultConfig();
  ControllerBlocks unknown_input = ComputedTorqueWithFixedSliders(config);
  unknown_input.slider = std::make_unique<systems::PassThrough>(4);
  EXPECT_THAT([&] { ClosedLoop loop(config, std::move(unknown_input)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "the slider block 'pass_through' takes an input that is not a closed-loop signal "
                  "(DiagramBuilder::ConnectInputsByName: input port 'u' of system 'pass_through' has no signal of its "
                  "name; the signals are: desired_acceleration, desired_pose")));
  // A combined block must command both, by name.
  EXPECT_THAT(
      [&] {
        ControllerBlocks combined;
        combined.combined = std::make_unique<ParkedSliders>();
        ClosedLoop loop(config, std::move(combined));
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("the combined block 'parked' has no output port 'tension_command'")));
  EXPECT_THAT(
      [&] {
        ControllerBlocks both = ComputedTorqueWithFixedSliders(config);
        both.combined = std::make_unique<ParkedSliders>();
        ClosedLoop loop(config, std::move(both));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("a combined block takes the place of both")));
}

}  // namespace
}  // namespace rcdpr::cdpr
