#include "diagrams/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/primitives/adder.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/pass_through.h"
#include "systems/primitives/zero_order_hold.h"

namespace rcdpr::diagrams {
namespace {

using systems::Adder;
using systems::Gain;
using systems::PassThrough;
using systems::ZeroOrderHold;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string BuildError(DiagramBuilder* builder) {
  try {
    builder->Build("loop");
  } catch (const std::logic_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "Build() did not throw";
  return {};
}

TEST(DiagramBuilder, RejectsMismatchedSizesNamingBothPorts) {
  DiagramBuilder builder;
  auto* plant = builder.AddNamedSystem("plant", std::make_unique<PassThrough>(3));
  auto* controller = builder.AddNamedSystem("controller", std::make_unique<PassThrough>(4));
  builder.Connect(plant->get_output_port(0), controller->get_input_port(0));
  EXPECT_THAT(BuildError(&builder),
              HasSubstr("mismatched sizes connecting output port 'y' (size 3) of system 'plant' to input port 'u' "
                        "(size 4) of system 'controller'"));
}

TEST(DiagramBuilder, RejectsAnInputConnectedTwice) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<PassThrough>(1));
  auto* b = builder.AddNamedSystem("b", std::make_unique<PassThrough>(1));
  auto* c = builder.AddNamedSystem("c", std::make_unique<PassThrough>(1));
  builder.Connect(*a, *c);
  builder.Connect(*b, *c);
  builder.ExportInput(c->get_input_port(0), "external");
  EXPECT_THAT(BuildError(&builder),
              HasSubstr("input port 'u' of system 'c' is connected more than once: by output port 'y' of system 'a' "
                        "and by output port 'y' of system 'b' and by diagram input 'external'"));
}

// A system stands for its only port on either end of a connection.
TEST(DiagramBuilder, ConnectsASystemToAPortAndAPortToASystem) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem("source", std::make_unique<PassThrough>(1));
  auto* adder = builder.AddNamedSystem("adder", std::make_unique<Adder>(2, 1));
  auto* gain = builder.AddNamedSystem("gain", std::make_unique<Gain>(3.0, 1));
  builder.Connect(*source, adder->get_input_port(0));
  builder.Connect(*source, adder->get_input_port(1));
  builder.Connect(adder->get_output_port(0), *gain);
  builder.ExportInput(source->get_input_port(0), "u");
  builder.ExportOutput(gain->get_output_port(0), "y");
  auto diagram = builder.Build("mixed");
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 12.0);  // 3 (2 + 2)
}

TEST(DiagramBuilder, NamesTheSystemWithoutASinglePort) {
  DiagramBuilder builder;
  auto* adder = builder.AddNamedSystem("adder", std::make_unique<Adder>(2, 1));
  auto* gain = builder.AddNamedSystem("gain", std::make_unique<Gain>(3.0, 1));
  EXPECT_THAT(
      [&] { builder.Connect(gain->get_output_port(0), *adder); },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          "connecting output port 'y' of system 'gain' to system 'adder' needs one input port on it (it has 2)")));
  EXPECT_THAT([&] { builder.Connect(*gain, *adder); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("connecting system 'gain' to system 'adder' needs one input port on it (it has 2)")));
}

TEST(DiagramBuilder, RejectsForeignSystems) {
  PassThrough foreign(1);
  foreign.set_name("stranger");
  DiagramBuilder builder;
  auto* mine = builder.AddNamedSystem("mine", std::make_unique<PassThrough>(1));
  builder.Connect(foreign, *mine);
  builder.ExportOutput(foreign.get_output_port(0), "out");
  const std::string error = BuildError(&builder);
  EXPECT_THAT(error, HasSubstr("Connect: system 'stranger' (connecting output port 'y' of system 'stranger' to input "
                               "port 'u' of system 'mine') was not added to this builder"));
  EXPECT_THAT(error, HasSubstr("ExportOutput: system 'stranger'"));
}

TEST(DiagramBuilder, RejectsDuplicateAndEmptyNames) {
  DiagramBuilder builder;
  builder.AddSystem<PassThrough>(1);
  builder.AddSystem<PassThrough>(1);
  builder.AddNamedSystem("", std::make_unique<PassThrough>(1));
  const std::string error = BuildError(&builder);
  EXPECT_THAT(error, HasSubstr("duplicate system name 'pass_through' (systems #0, #1)"));
  EXPECT_THAT(error, HasSubstr("system #2 (in order of AddSystem) has an empty name"));
}

TEST(DiagramBuilder, RejectsAlgebraicLoopsListingTheCycle) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(0.5, 1));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(2.0, 1));
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  EXPECT_THAT(BuildError(&builder),
              HasSubstr("algebraic loop (a cycle through direct-feedthrough ports): output 'y' of 'a' -> input 'u' "
                        "of 'b' -> output 'y' of 'b' -> input 'u' of 'a' -> output 'y' of 'a'"));
}

TEST(DiagramBuilder, ReportsEveryProblemAtOnce) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(0.5, 1));
  auto* b = builder.AddNamedSystem("b", std::make_unique<PassThrough>(2));
  auto* self = builder.AddNamedSystem("self", std::make_unique<Gain>(1.0, 1));
  builder.Connect(*a, *b);
  builder.Connect(*self, *self);
  builder.AddNamedSystem("a", std::make_unique<PassThrough>(1));
  const std::string error = BuildError(&builder);
  EXPECT_THAT(error, AllOf(HasSubstr("diagram 'loop' has 3 problems:"), HasSubstr("duplicate system name 'a'"),
                           HasSubstr("mismatched sizes"),
                           HasSubstr("output 'y' of 'self' -> input 'u' of 'self' -> output 'y' of 'self'")));
}

TEST(DiagramBuilder, AcceptsLoopsBrokenByState) {
  DiagramBuilder builder;
  auto* hold = builder.AddNamedSystem("hold", std::make_unique<ZeroOrderHold>(0.1, 1));
  auto* gain = builder.AddNamedSystem("gain", std::make_unique<Gain>(0.5, 1));
  builder.Connect(*hold, *gain);
  builder.Connect(*gain, *hold);
  EXPECT_NO_THROW(builder.Build("loop"));
}

TEST(DiagramBuilder, IsSpentAfterBuild) {
  DiagramBuilder builder;
  builder.AddSystem<PassThrough>(1);
  builder.Build();
  EXPECT_THAT([&] { builder.AddSystem<PassThrough>(1); },
              ThrowsMessage<std::logic_error>(HasSubstr("this builder already built its diagram")));
}

TEST(DiagramBuilder, RejectsFanOutOfDifferentSizes) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<PassThrough>(1));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Adder>(2, 2));
  builder.ExportInput(a->get_input_port(0), "u");
  builder.ExportInput(b->get_input_port(0), "u");
  EXPECT_THAT(BuildError(&builder), HasSubstr("diagram input 'u' feeds input port 'u' of system 'a' (size 1) and "
                                              "input port 'u0' of system 'b' (size 2)"));
}

}  // namespace
}  // namespace rcdpr::diagrams
