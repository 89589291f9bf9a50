#include "systems/primitives/delay_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/sequence_source.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A sequence that changes every period (a controller's held output) through a delay of d
// periods: the value held over period k is the output over period k + d, exactly. (Before that
// the output is the line's initial value, and in period d - 1 the sequence's value before its
// first event, which the line's first sample at t = 0 saw.)
TEST(DelayLine, DelaysAHeldSignalByExactlyItsSteps) {
  constexpr double kPeriod = 0.001;
  constexpr int kSteps = 7;
  std::vector<Eigen::VectorXd> values;
  for (int k = 0; k < 40; ++k) values.push_back(Eigen::Vector2d(k + 1.0, -(k + 1.0)));
  diagrams::DiagramBuilder builder;
  auto* source = builder.AddSystem<SequenceSource>("u", values, kPeriod, Eigen::Vector2d::Zero());
  auto* delay = builder.AddSystem<DelayLine>(kPeriod, kSteps, Eigen::Vector2d(-5.0, 5.0));
  builder.Connect(*source, *delay);
  builder.ExportOutput(source->get_output_port(0), "u");
  builder.ExportOutput(delay->get_output_port(0), "y");
  auto diagram = builder.Build("delayed");
  EXPECT_DOUBLE_EQ(delay->delay_s(), kSteps * kPeriod);
  Simulator simulator(*diagram);
  std::vector<Eigen::VectorXd> inputs, outputs;
  for (int k = 0; k < 30; ++k) {
    simulator.AdvanceTo((k + 0.5) * kPeriod);  // inside period k, after its updates
    inputs.push_back(diagram->GetOutputPort("u").Eval(simulator.get_context()));
    outputs.push_back(diagram->GetOutputPort("y").Eval(simulator.get_context()));
  }
  for (int k = 0; k < 30; ++k) {
    Eigen::VectorXd expected = Eigen::Vector2d(-5.0, 5.0);
    if (k == kSteps - 1) expected = Eigen::Vector2d::Zero();
    if (k >= kSteps) expected = inputs[k - kSteps];
    EXPECT_EQ(outputs[k], expected) << "period " << k;
  }
}

TEST(DelayLine, HasNoFeedthroughAndRejectsNonsense) {
  const DelayLine delay(0.01, 3, Eigen::Vector3d::Zero());
  EXPECT_FALSE(delay.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(delay.get_output_port(0).size(), 3);
  EXPECT_THAT([] { DelayLine(0.01, 0, Eigen::Vector3d::Zero()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the delay must be 1 to 100000 periods, got 0")));
  EXPECT_THAT([] { DelayLine(0.0, 2, Eigen::Vector3d::Zero()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the period must be a finite time > 0 s")));
}

}  // namespace
}  // namespace rcdpr::systems
