#include "diagrams/diagram.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/diagram_builder.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/zero_order_hold.h"
#include "tests/test_utilities/counting_system.h"

namespace rcdpr::diagrams {
namespace {

using systems::Adder;
using systems::Gain;
using test::CountingPassThrough;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// inner: y = 2 * counting(u) (counting adds time), exported as input "u", output "y".
std::unique_ptr<Diagram> MakeInner(CountingPassThrough** counting) {
  DiagramBuilder builder;
  *counting = builder.AddNamedSystem("counting", std::make_unique<CountingPassThrough>(2));
  auto* gain = builder.AddNamedSystem("double", std::make_unique<Gain>(2.0, 2));
  builder.Connect(**counting, *gain);
  builder.ExportInput((*counting)->get_input_port(0), "u");
  builder.ExportOutput(gain->get_output_port(0), "y");
  return builder.Build("inner");
}

// outer: sum = inner(a) + a, with "a" fanned out to both.
struct Outer {
  std::unique_ptr<Diagram> diagram;
  const Diagram* inner;
  CountingPassThrough* counting;
};

Outer MakeOuter() {
  Outer outer;
  DiagramBuilder builder;
  auto* inner = builder.AddSystem(MakeInner(&outer.counting));
  auto* adder = builder.AddNamedSystem("adder", std::make_unique<Adder>(2, 2));
  builder.Connect(inner->get_output_port(0), adder->get_input_port(0));
  builder.ExportInput(inner->get_input_port(0), "a");
  builder.ExportInput(adder->get_input_port(1), "a");
  builder.ExportOutput(adder->get_output_port(0), "sum");
  outer.inner = inner;
  outer.diagram = builder.Build("outer");
  return outer;
}

TEST(Diagram, EvaluatesThroughNestedDiagramsAndFanOut) {
  Outer outer = MakeOuter();
  auto context = outer.diagram->CreateDefaultContext();
  ASSERT_EQ(outer.diagram->num_input_ports(), 1);
  outer.diagram->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1.0, -1.0));
  EXPECT_EQ(outer.diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(3.0, -3.0));
  context->SetTime(0.25);
  EXPECT_EQ(outer.diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(3.5, -2.5));
  EXPECT_EQ(outer.diagram->get_input_port(0).Eval(*context), Eigen::Vector2d(1.0, -1.0));
}

TEST(Diagram, CachesAcrossSubsystemsAndInvalidatesDownstream) {
  Outer outer = MakeOuter();
  auto context = outer.diagram->CreateDefaultContext();
  const auto& input = outer.diagram->get_input_port(0);
  const auto& output = outer.diagram->get_output_port(0);
  input.FixValue(context.get(), Eigen::Vector2d(1.0, 2.0));
  output.Eval(*context);
  output.Eval(*context);
  EXPECT_EQ(outer.counting->calls(), 1);
  input.FixValue(context.get(), Eigen::Vector2d(5.0, 6.0));
  EXPECT_EQ(output.Eval(*context), Eigen::Vector2d(15.0, 18.0));
  EXPECT_EQ(outer.counting->calls(), 2);
}

TEST(Diagram, ReportsFeedthroughThroughItsSubsystems) {
  Outer outer = MakeOuter();
  EXPECT_TRUE(outer.diagram->HasDirectFeedthrough(0, 0));
  DiagramBuilder builder;
  auto* hold = builder.AddNamedSystem("hold", std::make_unique<systems::ZeroOrderHold>(0.1, 1));
  builder.ExportInput(hold->get_input_port(0), "u");
  builder.ExportOutput(hold->get_output_port(0), "y");
  EXPECT_FALSE(builder.Build("held")->HasDirectFeedthrough(0, 0));
}

TEST(Diagram, FindsSubsystemContextsAtAnyDepth) {
  Outer outer = MakeOuter();
  auto context = outer.diagram->CreateDefaultContext();
  const systems::Context& counting_context = outer.diagram->GetSubsystemContext(*outer.counting, *context);
  EXPECT_EQ(&counting_context.get_system(), outer.counting);
  EXPECT_EQ(&outer.diagram->GetSubsystemByName("adder"), &outer.diagram->get_subsystem(1));
  EXPECT_THAT([&] { outer.diagram->GetSubsystemByName("nobody"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no subsystem 'nobody' (it has: 'inner', 'adder')")));
}

TEST(Diagram, UnfixedExportedInputThrowsNamingBothPorts) {
  Outer outer = MakeOuter();
  auto context = outer.diagram->CreateDefaultContext();
  EXPECT_THAT([&] { outer.diagram->get_output_port(0).Eval(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr("exported as input port 'a' of system 'outer', is neither "
                                                        "connected nor fixed")));
}

TEST(Diagram, RefusesToFixAConnectedOrExportedSubsystemInput) {
  Outer outer = MakeOuter();
  auto context = outer.diagram->CreateDefaultContext();
  systems::Context& counting_context = outer.diagram->GetMutableSubsystemContext(*outer.counting, context.get());
  EXPECT_THAT([&] { outer.counting->get_input_port(0).FixValue(&counting_context, Eigen::Vector2d::Zero()); },
              ThrowsMessage<std::logic_error>(
                  HasSubstr("it is exported as input port 'u' of system 'inner'; fix that port instead")));
  const auto& adder = outer.diagram->GetSubsystemByName("adder");
  systems::Context& adder_context = outer.diagram->GetMutableSubsystemContext(adder, context.get());
  EXPECT_THAT([&] { adder.get_input_port(0).FixValue(&adder_context, Eigen::Vector2d::Zero()); },
              ThrowsMessage<std::logic_error>(HasSubstr("it is connected to output port 'y' of system 'inner'")));
}

TEST(Diagram, GraphvizDrawsNestedClustersAndEdges) {
  Outer outer = MakeOuter();
  const std::string dot = outer.diagram->GetGraphvizString();
  EXPECT_THAT(dot, HasSubstr("subgraph cluster_s {"));
  EXPECT_THAT(dot, HasSubstr("subgraph cluster_s_0 {"));
  EXPECT_THAT(dot, HasSubstr("s_0_0:y0 -> s_0_1:u0;"));  // counting -> double inside inner
  EXPECT_THAT(dot, HasSubstr("s_0_y0 -> s_1:u0;"));      // inner's output -> adder
  EXPECT_THAT(dot, HasSubstr("s_u0 -> s_1:u1;"));        // the fanned-out input
}

}  // namespace
}  // namespace rcdpr::diagrams
