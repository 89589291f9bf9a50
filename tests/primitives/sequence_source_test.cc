#include "systems/primitives/sequence_source.h"

#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"

namespace rcdpr::systems {
namespace {

std::vector<Eigen::VectorXd> Values(std::initializer_list<double> values) {
  std::vector<Eigen::VectorXd> sequence;
  for (double v : values) sequence.push_back(Eigen::VectorXd::Constant(1, v));
  return sequence;
}

TEST(SequenceSource, PlaysOneValuePerPeriodFromTheEventAtZero) {
  SequenceSource source("y", Values({1.0, 2.0, 3.0}), 0.1, Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_EQ(source.num_input_ports(), 0);
  Simulator simulator(source);
  Context& context = simulator.get_mutable_context();
  EXPECT_EQ(source.GetOutputPort("y").Eval(context)[0], -1.0);  // before the first event
  simulator.AdvanceTo(0.05);
  EXPECT_EQ(source.GetOutputPort("y").Eval(context)[0], 1.0);
  simulator.AdvanceTo(0.1);  // the event at 0.1 s fires at the start of the next advance
  EXPECT_EQ(source.GetOutputPort("y").Eval(context)[0], 1.0);
  simulator.AdvanceTo(0.25);
  EXPECT_EQ(source.GetOutputPort("y").Eval(context)[0], 3.0);
}

TEST(SequenceSource, NamesItselfWhenItsValuesRunOut) {
  SequenceSource source("y", Values({1.0, 2.0}), 0.1, Eigen::VectorXd::Constant(1, 0.0));
  source.set_name("recorded_sliders");
  Simulator simulator(source);
  simulator.AdvanceTo(0.15);
  try {
    simulator.AdvanceTo(0.25);
    FAIL() << "expected an error past the last value";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("SequenceSource 'recorded_sliders': its 2 values end"), std::string::npos)
        << e.what();
  }
}

TEST(SequenceSource, RejectsValuesOfAnotherSize) {
  std::vector<Eigen::VectorXd> values = {Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3)};
  EXPECT_THROW(SequenceSource("y", values, 0.1, Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(SequenceSource("y", {}, 0.0, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace rcdpr::systems
