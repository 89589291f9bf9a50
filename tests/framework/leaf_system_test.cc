#include "systems/framework/leaf_system.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class TwoOutputs final : public LeafSystem {
 public:
  TwoOutputs() : LeafSystem("two") {
    DeclareVectorInputPort("a", 1);
    DeclareVectorInputPort("b", 1);
    DeclareDiscreteState(1);
    DeclareVectorOutputPort(
        "from_b", 1, [this](const Context& c, Eigen::Ref<Eigen::VectorXd> y) { y = get_input_port(1).Eval(c); },
        Prerequisites::Input(1));
    DeclareVectorOutputPort(
        "held", 1, [](const Context& c, Eigen::Ref<Eigen::VectorXd> y) { y = c.get_discrete_state(0); },
        Prerequisites::DiscreteState());
  }
};

class BadDeclarations final : public LeafSystem {
 public:
  enum class Mistake { kDuplicateInput, kZeroPeriod, kTwoUpdatesOnOneGroup, kNoDerivatives };
  explicit BadDeclarations(Mistake mistake) : LeafSystem("bad") {
    const int group = DeclareDiscreteState(1);
    auto noop = [](const Context&, Eigen::Ref<Eigen::VectorXd>) {};
    switch (mistake) {
      case Mistake::kDuplicateInput:
        DeclareVectorInputPort("u", 1);
        DeclareVectorInputPort("u", 2);
        break;
      case Mistake::kZeroPeriod: DeclarePeriodicDiscreteUpdate(0.0, 0.0, group, noop); break;
      case Mistake::kTwoUpdatesOnOneGroup:
        DeclarePeriodicDiscreteUpdate(0.1, 0.0, group, noop);
        DeclarePeriodicDiscreteUpdate(0.2, 0.0, group, noop);
        break;
      case Mistake::kNoDerivatives: DeclareContinuousState(1); break;
    }
  }
};

TEST(LeafSystem, TopologyAndFeedthroughFollowPrerequisites) {
  TwoOutputs system;
  EXPECT_EQ(system.num_input_ports(), 2);
  EXPECT_EQ(system.num_output_ports(), 2);
  EXPECT_EQ(system.num_discrete_state_groups(), 1);
  EXPECT_FALSE(system.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(system.HasDirectFeedthrough(1, 0));
  EXPECT_FALSE(system.HasDirectFeedthrough(1, 1));
  EXPECT_EQ(&system.GetInputPort("b"), &system.get_input_port(1));
  EXPECT_EQ(&system.GetOutputPort("held"), &system.get_output_port(1));
}

TEST(LeafSystem, PortLookupErrorsListTheNames) {
  TwoOutputs system;
  EXPECT_THAT([&] { system.GetInputPort("c"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("system 'two' has no input port 'c' (it has: 'a', 'b')")));
  EXPECT_THAT([&] { system.get_output_port(2); },
              ThrowsMessage<std::out_of_range>(HasSubstr("system 'two' has 2 output ports, asked for index 2")));
}

TEST(LeafSystem, RejectsBadDeclarations) {
  using M = BadDeclarations::Mistake;
  EXPECT_THAT([] { BadDeclarations b(M::kDuplicateInput); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("system 'bad' already has an input port 'u'")));
  EXPECT_THAT([] { BadDeclarations b(M::kZeroPeriod); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("needs a finite period > 0")));
  EXPECT_THAT([] { BadDeclarations b(M::kTwoUpdatesOnOneGroup); },
              ThrowsMessage<std::logic_error>(HasSubstr("discrete group 0 of system 'bad' already has an update")));
  BadDeclarations no_derivatives(M::kNoDerivatives);
  auto context = no_derivatives.CreateDefaultContext();
  Eigen::VectorXd derivatives(1);
  EXPECT_THAT([&] { no_derivatives.CalcTimeDerivatives(*context, derivatives); },
              ThrowsMessage<std::logic_error>(HasSubstr("does not override DoCalcTimeDerivatives")));
}

TEST(LeafSystem, GraphvizShowsPortsAndName) {
  TwoOutputs system;
  const std::string dot = system.GetGraphvizString();
  EXPECT_THAT(dot, HasSubstr("digraph \"two\""));
  EXPECT_THAT(dot, HasSubstr("{{<u0> a|<u1> b}|two|{<y0> from_b|<y1> held}}"));
}

}  // namespace
}  // namespace rcdpr::systems
