#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/diagram_builder.h"
#include "systems/framework/context.h"
#include "systems/framework/leaf_system.h"
#include "systems/framework/random_generator.h"
#include "systems/primitives/random_source.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A leaf with one of every kind of data a Context holds: 2 continuous states, a discrete group, a
// parameter, an abstract state (a string) and an input port. Output "sum" adds the numbers and
// the input (feedthrough), so a stale cache in a copy would show.
class AllDataSystem final : public LeafSystem {
 public:
  AllDataSystem() : LeafSystem("all_data") {
    DeclareContinuousState(Eigen::Vector2d(1.0, 2.0));
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, 3.0));
    DeclareNumericParameter(Eigen::VectorXd::Constant(1, 10.0));
    DeclareAbstractState(std::string("model"));
    DeclareVectorInputPort("u", 1);
    DeclareVectorOutputPort("sum", 1, [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
      y[0] = context.get_continuous_state().sum() + context.get_discrete_state(0)[0] +
             context.get_numeric_parameter(0)[0] + get_input_port(0).Eval(context)[0];
    });
  }
  void DoCalcTimeDerivatives(const Context&, Eigen::Ref<Eigen::VectorXd> d) const override { d.setZero(); }
};

std::unique_ptr<Context> ChangedContext(const AllDataSystem& system) {
  auto context = system.CreateDefaultContext();
  context->SetTime(2.5);
  context->SetContinuousState(Eigen::Vector2d(-1.0, 7.0));
  context->SetDiscreteState(0, Eigen::VectorXd::Constant(1, 4.0));
  context->SetNumericParameter(0, Eigen::VectorXd::Constant(1, 20.0));
  context->get_mutable_abstract_state<std::string>(0) = "changed";
  system.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 100.0));
  context->SetRandomSeed(42);
  return context;
}

TEST(ContextClone, CopiesEveryKindOfData) {
  AllDataSystem system;
  auto original = ChangedContext(system);
  EXPECT_EQ(system.get_output_port(0).Eval(*original)[0], 130.0);  // fills the original's cache
  const auto copy = original->Clone();
  EXPECT_EQ(&copy->get_system(), &system);
  EXPECT_TRUE(copy->is_root());
  EXPECT_EQ(copy->get_time(), 2.5);
  EXPECT_EQ(copy->get_continuous_state(), Eigen::Vector2d(-1.0, 7.0));
  EXPECT_EQ(copy->get_discrete_state(0)[0], 4.0);
  EXPECT_EQ(copy->get_numeric_parameter(0)[0], 20.0);
  EXPECT_EQ(copy->get_abstract_state<std::string>(0), "changed");
  EXPECT_EQ(copy->get_random_seed(), 42u);
  EXPECT_EQ(system.get_input_port(0).Eval(*copy)[0], 100.0);
  EXPECT_EQ(system.get_output_port(0).Eval(*copy)[0], 130.0);
}

TEST(ContextClone, CopyAndOriginalAreIndependent) {
  AllDataSystem system;
  auto original = ChangedContext(system);
  const double original_sum = system.get_output_port(0).Eval(*original)[0];
  auto copy = original->Clone();
  copy->SetTime(9.0);
  copy->SetContinuousState(Eigen::Vector2d(0.0, 0.0));
  copy->SetDiscreteState(0, Eigen::VectorXd::Constant(1, 0.0));
  copy->SetNumericParameter(0, Eigen::VectorXd::Constant(1, 0.0));
  copy->get_mutable_abstract_state<std::string>(0) = "copy's";
  system.get_input_port(0).FixValue(copy.get(), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*copy)[0], 1.0);
  EXPECT_EQ(original->get_time(), 2.5);
  EXPECT_EQ(original->get_continuous_state(), Eigen::Vector2d(-1.0, 7.0));
  EXPECT_EQ(original->get_abstract_state<std::string>(0), "changed");
  EXPECT_EQ(system.get_output_port(0).Eval(*original)[0], original_sum);
  // And the other way round: writing the original leaves the copy alone.
  original->SetContinuousState(Eigen::Vector2d(50.0, 50.0));
  EXPECT_EQ(copy->get_continuous_state(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*copy)[0], 1.0);
}

TEST(ContextClone, RandomEnginesContinueTheSameSequence) {
  RandomSource source(RandomSource::Distribution::kGaussian, 1, 0.1);
  auto original = source.CreateDefaultContext();
  original->SetRandomSeed(7);
  original->get_mutable_scratch<RandomGenerator>(0).Normal();  // move away from the seed's start
  auto copy = original->Clone();
  RandomGenerator& original_engine = original->get_mutable_scratch<RandomGenerator>(0);
  RandomGenerator& copy_engine = copy->get_mutable_scratch<RandomGenerator>(0);
  EXPECT_NE(&original_engine, &copy_engine);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(original_engine.NextU64(), copy_engine.NextU64()) << "draw " << i;
}

TEST(ContextClone, CopiesEverySubcontextOfADiagram) {
  diagrams::DiagramBuilder builder;
  auto* first = builder.AddNamedSystem("first", std::make_unique<AllDataSystem>());
  auto* second = builder.AddNamedSystem("second", std::make_unique<AllDataSystem>());
  builder.Connect(first->get_output_port(0), second->get_input_port(0));
  builder.ExportInput(first->get_input_port(0), "u");
  builder.ExportOutput(second->get_output_port(0), "y");
  const auto diagram = builder.Build("pair");
  auto original = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(original.get(), Eigen::VectorXd::Constant(1, 5.0));
  original->get_mutable_subcontext(1).SetNumericParameter(0, Eigen::VectorXd::Constant(1, -4.0));
  original->get_mutable_subcontext(0).get_mutable_abstract_state<std::string>(0) = "first's";
  original->SetRandomSeed(3);
  const auto copy = original->Clone();
  EXPECT_EQ(diagram->get_output_port(0).Eval(*copy)[0], diagram->get_output_port(0).Eval(*original)[0]);
  EXPECT_EQ(copy->get_subcontext(1).get_numeric_parameter(0)[0], -4.0);
  EXPECT_EQ(copy->get_subcontext(0).get_abstract_state<std::string>(0), "first's");
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(copy->get_subcontext(i).get_random_seed(), original->get_subcontext(i).get_random_seed());
  }
}

TEST(ContextClone, RefusesASubcontext) {
  diagrams::DiagramBuilder builder;
  builder.AddNamedSystem("only", std::make_unique<AllDataSystem>());
  const auto diagram = builder.Build("single");
  const auto context = diagram->CreateDefaultContext();
  EXPECT_THAT([&] { context->get_subcontext(0).Clone(); },
              ThrowsMessage<std::logic_error>(HasSubstr("Context::Clone: only a root context can be cloned, called on "
                                                        "the subcontext of system 'only' in diagram 'single'")));
}

}  // namespace
}  // namespace rcdpr::systems
