#include "cdpr/blocks/input_replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/vector_log_sink.h"
#include "tests/test_utilities/mass_spring_damper_solution.h"

namespace rcdpr::cdpr {
namespace {

TEST(InputReplay, HoldsEachRowUntilTheNext) {
  Eigen::VectorXd times(3);
  times << 0.0, 0.1, 0.3;
  Eigen::MatrixXd commands(3, 8);
  for (int r = 0; r < 3; ++r) commands.row(r).setConstant(r + 1.0);
  commands(2, 7) = 9.0;
  const InputReplay replay(times, commands);
  systems::Simulator simulator(replay);
  // At a switch time itself the row switches with the updates due then, as a zero-order hold's sample.
  for (const auto& [time, row] : std::vector<std::pair<double, int>>{
           {0.0, 0}, {0.099, 0}, {0.1, 0}, {0.1000001, 1}, {0.2999, 1}, {0.3, 1}, {0.3000001, 2}, {7.0, 2}}) {
    simulator.AdvanceTo(time);
    const systems::Context& context = simulator.get_context();
    EXPECT_EQ(replay.GetOutputPort("tension_command").Eval(context), commands.row(row).head<4>().transpose()) << time;
    EXPECT_EQ(replay.GetOutputPort("slider_command").Eval(context), commands.row(row).tail<4>().transpose()) << time;
  }
}

TEST(InputReplay, StartsFromTheRowOfTheStartTime) {
  Eigen::VectorXd times(3);
  times << 0.0, 0.1, 0.3;
  Eigen::MatrixXd commands(3, 8);
  for (int r = 0; r < 3; ++r) commands.row(r).setConstant(r + 1.0);
  const InputReplay replay(times, commands);
  for (const auto& [start, row] : std::vector<std::pair<double, int>>{{-1.0, 0}, {0.1, 1}, {0.2, 1}, {0.5, 2}}) {
    auto context = replay.CreateDefaultContext();
    context->SetTime(start);
    systems::Simulator simulator(replay, std::move(context));
    simulator.Initialize();
    EXPECT_EQ(replay.GetOutputPort("tension_command").Eval(simulator.get_context())[0], row + 1.0) << start;
  }
}

// The replay's times are off the simulator's 1 ms grid (a 1 ms log sets it): the force on a
// mass-spring-damper switches at exactly those times, as the piecewise closed form has it, and the
// per-step log sees the old row at the step that ends at a switch and the new one after it.
TEST(InputReplay, SwitchesOffTheStepGridAtTheFileTimes) {
  constexpr double kMass = 1.0, kStiffness = 4.0, kDamping = 0.4;
  Eigen::VectorXd times(4);
  times << 0.0, 0.01234, 0.03719, 0.05871;
  Eigen::VectorXd forces(4);
  forces << 0.5, -1.0, 2.0, 0.25;
  Eigen::MatrixXd commands = Eigen::MatrixXd::Zero(4, 8);
  commands.col(0) = forces;
  diagrams::DiagramBuilder builder;
  auto* replay = builder.AddSystem<InputReplay>(times, commands);
  auto* split = builder.AddSystem<systems::Demultiplexer>(std::vector<int>{1, 3});
  auto* plant = builder.AddSystem<systems::MassSpringDamper>(kMass, kStiffness, kDamping);
  auto* grid = builder.AddNamedSystem("grid", std::make_unique<systems::VectorLogSink>(2, 0.001, 200));
  auto* steps = builder.AddNamedSystem("steps", std::make_unique<systems::VectorLogSink>(4, 0.0, 400));
  builder.Connect(replay->GetOutputPort("tension_command"), split->get_input_port(0));
  builder.Connect(split->get_output_port(0), plant->get_input_port(0));
  builder.Connect(*plant, *grid);
  builder.Connect(replay->GetOutputPort("tension_command"), steps->get_input_port(0));
  auto diagram = builder.Build("replayed_plant");
  for (systems::IntegratorType type : {systems::IntegratorType::kCvodeBdf, systems::IntegratorType::kRungeKutta4}) {
    systems::IntegratorConfig config;
    config.type = type;
    config.relative_tolerance = 1e-11;
    config.absolute_tolerance = 1e-13;
    systems::Simulator simulator(*diagram, nullptr, config);
    constexpr double kEnd = 0.08;
    simulator.AdvanceTo(kEnd);
    Eigen::Vector2d exact = Eigen::Vector2d::Zero();
    for (int k = 0; k < 4; ++k) {
      const double until = k + 1 < 4 ? times[k + 1] : kEnd;
      exact =
          test::MassSpringDamperSolution(kMass, kDamping, kStiffness, forces[k], exact[0], exact[1], until - times[k]);
    }
    const auto simulated = diagram->GetSubsystemContext(*plant, simulator.get_context()).get_continuous_state();
    // RK4's error at 1 ms steps is of order h^4; a switch off by the 1e-10 s tolerance moves the
    // state by about 1e-10 times the force change.
    EXPECT_LT((simulated - exact).cwiseAbs().maxCoeff(), 1e-9) << static_cast<int>(type);
    const systems::VectorLog& log = steps->GetLog(diagram->GetSubsystemContext(*steps, simulator.get_context()));
    for (int k = 1; k < 4; ++k) {
      int at = 0;
      while (log.sample_times()[at] < times[k]) ++at;
      // The step that ends at the switch (within the tolerance after it) still holds row k - 1.
      EXPECT_LE(log.sample_times()[at] - times[k], 1e-10) << "switch " << k;
      EXPECT_EQ(log.data()(0, at), forces[k - 1]) << "switch " << k;
      EXPECT_EQ(log.data()(0, at + 1), forces[k]) << "switch " << k;
    }
    EXPECT_EQ(simulator.get_statistics().witness_events, 3);
  }
}

TEST(InputReplay, RejectsTimesThatDoNotIncrease) {
  Eigen::VectorXd times(2);
  times << 0.1, 0.1;
  EXPECT_THROW(InputReplay(times, Eigen::MatrixXd::Zero(2, 8)), std::invalid_argument);
  EXPECT_THROW(InputReplay(times.head(1), Eigen::MatrixXd::Zero(1, 7)), std::invalid_argument);
}

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kHeader = "t,tau1,tau2,tau3,tau4,ls1,ls2,ls3,ls4";

TEST(RecordedInputs, ReadsTheColumnsByNameWithTheirLines) {
  const RecordedInputs inputs = ParseRecordedInputs(
      "note,ls4,ls3,ls2,ls1,tau4,tau3,tau2,tau1,t\n7,8,7,6,5,4,3,2,1,0\n\n7,0,0,0,0.5,1,1,1,1,0.25\n", "in.csv");
  ASSERT_EQ(inputs.times_s.size(), 2);
  EXPECT_EQ(inputs.times_s[1], 0.25);
  EXPECT_EQ(Eigen::VectorXd(inputs.commands.row(0).transpose()),
            (Eigen::VectorXd(8) << 1, 2, 3, 4, 5, 6, 7, 8).finished());
  EXPECT_EQ(inputs.line_numbers, (std::vector<int>{2, 4}));
}

TEST(RecordedInputs, NamesTheFileLineOfEachProblem) {
  EXPECT_THAT(
      [] {
        ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n0.1,1,1,1,1,0,0,0,0\n\n0.1,1,1,1,1,0,0,0,0\n", "a.csv");
      },
      ThrowsMessage<std::runtime_error>(
          HasSubstr("a.csv:5: t = 0.1 s does not come after t = 0.1 s of line 3 (times must increase)")));
  EXPECT_THAT([] { ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n600.5,1,1,1,1,0,0,0,0\n", "b.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("b.csv:3: t = 600.5 s is beyond the longest replay, 600 s")));
  EXPECT_THAT([] { ParseRecordedInputs(kHeader + "\n0,1,1,1,1,0,0,0,0\n", "c.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("c.csv: the inputs must reach a time t > 0 s")));
  EXPECT_THAT([] { ParseRecordedInputs("t,tau1\n0,1\n", "d.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("d.csv:1: missing column 'tau2'")));
  EXPECT_THAT([] { ReadRecordedInputs("/nonexistent.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent.csv: cannot open the CSV file")));
}

}  // namespace
}  // namespace rcdpr::cdpr
