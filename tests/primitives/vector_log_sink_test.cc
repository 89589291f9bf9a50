#include "systems/primitives/vector_log_sink.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"

namespace rcdpr::systems {
namespace {

TEST(VectorLogSink, RecordsPeriodicallyIntoItsContext) {
  VectorLogSink sink(2, 0.25);
  EXPECT_EQ(sink.num_output_ports(), 0);
  Simulator simulator(sink);
  sink.get_input_port(0).FixValue(&simulator.get_mutable_context(), Eigen::Vector2d(1.0, 2.0));
  simulator.AdvanceTo(1.0);
  const VectorLog& log = sink.GetLog(simulator.get_context());
  ASSERT_EQ(log.num_samples(), 5);
  EXPECT_EQ(log.sample_times()[4], 1.0);
  EXPECT_EQ(log.data().col(3), Eigen::Vector2d(1.0, 2.0));
  auto fresh = sink.CreateDefaultContext();
  EXPECT_EQ(sink.GetLog(*fresh).num_samples(), 0);
}

TEST(VectorLogSink, PerStepRecordingFollowsSimulatorSteps) {
  VectorLogSink sink(1);
  Simulator simulator(sink);
  sink.get_input_port(0).FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Constant(1, 3.0));
  simulator.AdvanceTo(0.5);
  simulator.AdvanceTo(0.7);
  const VectorLog& log = sink.GetLog(simulator.get_context());
  ASSERT_EQ(log.num_samples(), 3);  // Initialize and two steps
  EXPECT_EQ(log.sample_times()[2], 0.7);
}

TEST(VectorLogSink, RejectsANegativeReservation) {
  EXPECT_THAT([] { VectorLogSink sink(2, 0.0, -1); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("VectorLog: the samples to reserve must be >= 0, got -1")));
}

}  // namespace
}  // namespace rcdpr::systems
