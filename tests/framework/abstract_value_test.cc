#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/context.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A message of two words: what the abstract ports below carry.
struct Message {
  std::string greeting;
  std::vector<int> numbers;
};

// Writes a Message built from its abstract parameter (the greeting) and its abstract state (the
// numbers) on abstract output "message"; counts its evaluations.
class MessageSource final : public LeafSystem {
 public:
  MessageSource() : LeafSystem("source") {
    DeclareAbstractParameter(std::string("hello"));
    DeclareAbstractState(std::vector<int>{1, 2});
    DeclareScratch(std::string("notes"));
    DeclareAbstractOutputPort<Message>(
        "message", Message{},
        [this](const Context& context, Message* message) {
          ++calls_;
          message->greeting = context.get_abstract_parameter<std::string>(0);
          message->numbers = context.get_abstract_state<std::vector<int>>(0);
        },
        Prerequisites::Parameters() | Prerequisites::AbstractState());
  }
  mutable int calls_ = 0;
};

// Reads an abstract Message input; vector output "length" = the greeting's length plus the sum of
// the numbers (direct feedthrough).
class MessageReader final : public LeafSystem {
 public:
  MessageReader() : LeafSystem("reader") {
    DeclareAbstractInputPort("message", Message{"unset", {}});
    DeclareVectorOutputPort(
        "length", 1,
        [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          const Message& message = get_input_port(0).Eval<Message>(context);
          int sum = 0;
          for (int n : message.numbers) sum += n;
          y[0] = static_cast<double>(message.greeting.size()) + sum;
        },
        Prerequisites::Input(0));
  }
};

// A vector input of size 1 and an abstract double input, for the type errors.
class MixedInputs final : public LeafSystem {
 public:
  MixedInputs() : LeafSystem("mixed") {
    DeclareVectorInputPort("u", 1);
    DeclareAbstractInputPort("d", 0.0);
  }
};

TEST(AbstractPorts, CarryAValueFromOutputToInputAndCacheIt) {
  diagrams::DiagramBuilder builder;
  auto* source = builder.AddSystem<MessageSource>();
  auto* reader = builder.AddSystem<MessageReader>();
  builder.Connect(source->get_output_port(0), reader->get_input_port(0));
  builder.ExportOutput(source->get_output_port(0), "message");
  builder.ExportOutput(reader->get_output_port(0), "length");
  const auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(diagram->get_output_port(1).Eval(*context)[0], 5.0 + 3.0);
  EXPECT_EQ(diagram->get_output_port(0).Eval<Message>(*context).greeting, "hello");
  EXPECT_TRUE(diagram->get_output_port(0).is_abstract());
  EXPECT_EQ(source->calls_, 1);

  Context& source_context = context->get_mutable_subcontext(0);
  source_context.get_mutable_scratch<std::string>(0) = "scratch invalidates nothing";
  context->SetTime(4.0);
  diagram->get_output_port(1).Eval(*context);
  EXPECT_EQ(source->calls_, 1);
  source_context.get_mutable_abstract_parameter<std::string>(0) = "hi";
  EXPECT_EQ(diagram->get_output_port(1).Eval(*context)[0], 2.0 + 3.0);
  EXPECT_EQ(source->calls_, 2);
  source_context.get_mutable_abstract_state<std::vector<int>>(0).push_back(10);
  EXPECT_EQ(diagram->get_output_port(1).Eval(*context)[0], 2.0 + 13.0);
  EXPECT_EQ(source->calls_, 3);
}

TEST(AbstractPorts, FixedAbstractInputsInvalidateWhatReadsThem) {
  MessageReader reader;
  auto context = reader.CreateDefaultContext();
  EXPECT_THAT(
      [&] { reader.get_output_port(0).Eval(*context); },
      ThrowsMessage<std::logic_error>(HasSubstr("input port 'message' of system 'reader' is neither connected")));
  reader.get_input_port(0).FixAbstractValue(context.get(), Value<Message>(Message{"abc", {4}}));
  EXPECT_EQ(reader.get_output_port(0).Eval(*context)[0], 7.0);
  reader.get_input_port(0).FixAbstractValue(context.get(), Value<Message>(Message{"", {}}));
  EXPECT_EQ(reader.get_output_port(0).Eval(*context)[0], 0.0);
  EXPECT_THAT([&] { reader.get_input_port(0).FixAbstractValue(context.get(), Value<double>(1.0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("carries an abstract rcdpr::systems::(anonymous "
                                                             "namespace)::Message, got a value of type double")));
}

TEST(AbstractPorts, VectorAndAbstractAccessAreNotInterchangeable) {
  MixedInputs mixed;
  auto context = mixed.CreateDefaultContext();
  EXPECT_THAT([&] { mixed.get_input_port(1).Eval(*context); },
              ThrowsMessage<std::logic_error>(
                  HasSubstr("input port 'd' of system 'mixed' carries an abstract double; use Eval<T>")));
  EXPECT_THAT([&] { mixed.get_input_port(0).EvalAbstract(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr("carries a vector of size 1; use Eval / FixValue")));
  EXPECT_THAT([&] { mixed.get_input_port(1).FixValue(context.get(), Eigen::VectorXd::Zero(1)); },
              ThrowsMessage<std::logic_error>(HasSubstr("carries an abstract double")));
  mixed.get_input_port(1).FixAbstractValue(context.get(), Value<double>(2.5));
  EXPECT_THAT([&] { mixed.get_input_port(1).Eval<int>(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr("the value is a double, not a int")));
  EXPECT_EQ(mixed.get_input_port(1).Eval<double>(*context), 2.5);
}

TEST(AbstractPorts, BuildNamesBothPortsAndBothTypesOfAMismatch) {
  diagrams::DiagramBuilder builder;
  auto* source = builder.AddSystem<MessageSource>();
  auto* mixed = builder.AddSystem<MixedInputs>();
  auto* reader = builder.AddSystem<MessageReader>();
  builder.Connect(source->get_output_port(0), mixed->get_input_port(1));
  builder.Connect(source->get_output_port(0), mixed->get_input_port(0));
  builder.Connect(reader->get_output_port(0), reader->get_input_port(0));
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(AllOf(
                  HasSubstr("mismatched types connecting output port 'message' of system 'source' (an abstract "
                            "rcdpr::systems::(anonymous namespace)::Message) to input port 'd' of system 'mixed' (an "
                            "abstract double)"),
                  HasSubstr("to input port 'u' of system 'mixed' (a vector of size 1)"),
                  HasSubstr("output port 'length' of system 'reader' (a vector of size 1) to input port 'message' of "
                            "system 'reader' (an abstract"))));
}

TEST(AbstractPorts, OneExportedInputMayNotFeedTwoTypes) {
  diagrams::DiagramBuilder builder;
  auto* mixed = builder.AddSystem<MixedInputs>();
  auto* reader = builder.AddSystem<MessageReader>();
  builder.ExportInput(mixed->get_input_port(1), "in");
  builder.ExportInput(reader->get_input_port(0), "in");
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(HasSubstr("diagram input 'in' feeds input port 'd' of system 'mixed' "
                                                        "(an abstract double) and input port 'message'")));
}

TEST(AbstractPorts, ExportedAbstractInputsAreFixedOnTheDiagram) {
  diagrams::DiagramBuilder builder;
  auto* reader = builder.AddSystem<MessageReader>();
  builder.ExportInput(reader->get_input_port(0), "message");
  builder.ExportOutput(reader->get_output_port(0), "length");
  const auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  ASSERT_TRUE(diagram->get_input_port(0).is_abstract());
  diagram->get_input_port(0).FixAbstractValue(context.get(), Value<Message>(Message{"ab", {1, 1}}));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 4.0);
  const auto copy = context->Clone();
  diagram->get_input_port(0).FixAbstractValue(context.get(), Value<Message>(Message{"", {}}));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*copy)[0], 4.0);  // the copy has its own fixed value
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 0.0);
}

TEST(AbstractParametersAndState, CloneCopiesThemAndScratch) {
  MessageSource source;
  auto context = source.CreateDefaultContext();
  context->get_mutable_abstract_parameter<std::string>(0) = "changed";
  context->get_mutable_abstract_state<std::vector<int>>(0) = {7};
  context->get_mutable_scratch<std::string>(0) = "kept";
  const auto copy = context->Clone();
  context->get_mutable_abstract_state<std::vector<int>>(0).clear();
  EXPECT_EQ(copy->get_abstract_parameter<std::string>(0), "changed");
  EXPECT_EQ(copy->get_abstract_state<std::vector<int>>(0), std::vector<int>{7});
  EXPECT_EQ(copy->get_scratch<std::string>(0), "kept");
  EXPECT_EQ(source.get_output_port(0).Eval<Message>(*copy).numbers, std::vector<int>{7});
  source.SetDefaultContext(context.get());
  EXPECT_EQ(context->get_abstract_parameter<std::string>(0), "hello");
  EXPECT_EQ(source.get_output_port(0).Eval<Message>(*context).numbers, (std::vector<int>{1, 2}));
  EXPECT_THAT(
      [&] { context->get_abstract_parameter<std::string>(1); },
      ThrowsMessage<std::out_of_range>(HasSubstr("system 'source' has 1 abstract parameters, asked for index 1")));
}

// A counter in abstract state, advanced every 0.1 s up to `limit` and then held; output "count"
// reads it. Feeds the derivative of a continuous state x' = count, so the simulator's integrator
// resets show when an update changed what the derivative sees.
class AbstractCounter final : public LeafSystem {
 public:
  explicit AbstractCounter(int limit) : LeafSystem("counter") {
    DeclareContinuousState(1);
    DeclareAbstractState(0);
    DeclarePeriodicAbstractUpdate<int>(0.1, 0.0, 0, [limit](const Context& context, int* next) {
      EXPECT_EQ(*next, context.get_abstract_state<int>(0));  // starts from the current value
      if (*next < limit) ++*next;
    });
    DeclareVectorOutputPort(
        "count", 1,
        [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          ++calls_;
          y[0] = context.get_abstract_state<int>(0);
        },
        Prerequisites::AbstractState());
  }
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> d) const override {
    d[0] = context.get_abstract_state<int>(0);
  }
  mutable int calls_ = 0;
};

TEST(AbstractUpdates, AdvanceAbstractStateAndWriteOnlyChanges) {
  AbstractCounter counter(3);
  Simulator simulator(counter);
  simulator.AdvanceTo(1.0);  // updates at 0, 0.1, ..., 0.9: the count reaches 3 at t = 0.2
  const Context& context = simulator.get_context();
  EXPECT_EQ(context.get_abstract_state<int>(0), 3);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 10);
  // x = integral of the count: 1 on [0, 0.1), 2 on [0.1, 0.2), 3 after.
  EXPECT_NEAR(context.get_continuous_state()[0], 0.1 + 0.2 + 3 * 0.8, 1e-9);
  // One reset at Initialize and one per change of the count (3), none for the 7 that kept it.
  EXPECT_EQ(simulator.get_statistics().integrator_resets, 4);
  const int calls = counter.calls_;
  counter.get_output_port(0).Eval(context);
  counter.get_output_port(0).Eval(context);
  EXPECT_EQ(counter.calls_, calls + 1);
}

TEST(AbstractUpdates, DeclarationErrorsNameTheSystem) {
  class Bad final : public LeafSystem {
   public:
    explicit Bad(int which) : LeafSystem("bad") {
      DeclareAbstractState(0);
      const AbstractUpdateCallback keep = [](const Context&, AbstractValue*) {};
      if (which == 0) DeclarePeriodicAbstractUpdate(0.1, 0.0, 1, keep);
      if (which == 1) DeclarePeriodicAbstractUpdate(0.0, 0.0, 0, keep);
      if (which == 2) {
        DeclarePeriodicAbstractUpdate(0.1, 0.0, 0, keep);
        DeclarePeriodicAbstractUpdate(0.2, 0.0, 0, keep);
      }
      if (which == 3) DeclarePeriodicAbstractUpdate<int>(0.1, 0.0, 0, nullptr);
    }
  };
  EXPECT_THAT([] { Bad(0); }, ThrowsMessage<std::out_of_range>(HasSubstr("system 'bad' has 1 abstract states")));
  EXPECT_THAT([] { Bad(1); }, ThrowsMessage<std::invalid_argument>(HasSubstr("needs a finite period > 0")));
  EXPECT_THAT([] { Bad(2); }, ThrowsMessage<std::logic_error>(HasSubstr("abstract state 0 of system 'bad' already")));
  EXPECT_THAT([] { Bad(3); }, ThrowsMessage<std::invalid_argument>(HasSubstr("system 'bad' gave no update callback")));
}

}  // namespace
}  // namespace rcdpr::systems
