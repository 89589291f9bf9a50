#include "systems/framework/context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/leaf_system.h"
#include "tests/test_utilities/counting_system.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A leaf with every kind of state: 2 continuous states, groups of size 1 and 3, a parameter, an
// abstract state and a scratch value. Output "sum" = sum of everything numeric, prerequisites:
// state + parameters.
class EverythingSystem final : public LeafSystem {
 public:
  EverythingSystem() : LeafSystem("everything") {
    DeclareContinuousState(Eigen::Vector2d(1.0, 2.0));
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, 3.0));
    DeclareDiscreteState(Eigen::Vector3d(4.0, 5.0, 6.0));
    DeclareNumericParameter(Eigen::VectorXd::Constant(1, 10.0));
    DeclareAbstractState(std::string("model"));
    DeclareScratch(std::string("scratch"));
    DeclareVectorOutputPort(
        "sum", 1,
        [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          ++calls_;
          y[0] = context.get_continuous_state().sum() + context.get_discrete_state(0).sum() +
                 context.get_discrete_state(1).sum() + context.get_numeric_parameter(0)[0];
        },
        Prerequisites::State() | Prerequisites::Parameters());
  }
  void DoCalcTimeDerivatives(const Context&, Eigen::Ref<Eigen::VectorXd> d) const override { d.setZero(); }
  mutable int calls_ = 0;
};

TEST(Context, StartsWithDeclaredDefaults) {
  EverythingSystem system;
  auto context = system.CreateDefaultContext();
  EXPECT_EQ(context->get_time(), 0.0);
  EXPECT_EQ(context->get_continuous_state(), Eigen::Vector2d(1.0, 2.0));
  ASSERT_EQ(context->num_discrete_state_groups(), 2);
  EXPECT_EQ(context->get_discrete_state(1), Eigen::Vector3d(4.0, 5.0, 6.0));
  EXPECT_EQ(context->get_numeric_parameter(0)[0], 10.0);
  EXPECT_EQ(context->get_abstract_state<std::string>(0), "model");
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 31.0);
}

TEST(Context, CachesOutputsUntilAPrerequisiteChanges) {
  EverythingSystem system;
  auto context = system.CreateDefaultContext();
  system.get_output_port(0).Eval(*context);
  system.get_output_port(0).Eval(*context);
  EXPECT_EQ(system.calls_, 1);
  context->SetTime(1.0);  // not a prerequisite
  system.get_output_port(0).Eval(*context);
  EXPECT_EQ(system.calls_, 1);
  context->get_mutable_continuous_state()[0] = 100.0;
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 130.0);
  EXPECT_EQ(system.calls_, 2);
  context->SetDiscreteState(1, Eigen::Vector3d::Zero());
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 115.0);
  context->SetNumericParameter(0, Eigen::VectorXd::Constant(1, 0.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 105.0);
  EXPECT_EQ(system.calls_, 4);
  context->get_mutable_scratch<std::string>(0) = "changed";  // scratch is never a prerequisite
  system.get_output_port(0).Eval(*context);
  EXPECT_EQ(system.calls_, 4);
  context->get_mutable_abstract_state<std::string>(0) = "changed";  // part of Prerequisites::State()
  system.get_output_port(0).Eval(*context);
  EXPECT_EQ(system.calls_, 5);
}

TEST(Context, InputChangesInvalidateFeedthroughOutputs) {
  test::CountingPassThrough system(2);
  auto context = system.CreateDefaultContext();
  system.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*context), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*context), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(system.calls(), 1);
  system.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(3.0, 4.0));
  EXPECT_EQ(system.get_output_port(0).Eval(*context), Eigen::Vector2d(3.0, 4.0));
  context->SetTime(0.5);
  EXPECT_EQ(system.get_output_port(0).Eval(*context), Eigen::Vector2d(3.5, 4.5));
  EXPECT_EQ(system.calls(), 3);
}

TEST(Context, UnfixedInputThrowsNamingThePort) {
  test::CountingPassThrough system(2);
  auto context = system.CreateDefaultContext();
  EXPECT_THAT(
      [&] { system.get_output_port(0).Eval(*context); },
      ThrowsMessage<std::logic_error>(HasSubstr("input port 'u' of system 'counting' is neither connected nor fixed")));
}

TEST(Context, RejectsWrongSizesAndIndices) {
  EverythingSystem system;
  auto context = system.CreateDefaultContext();
  EXPECT_THAT([&] { context->SetContinuousState(Eigen::Vector3d::Zero()); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the continuous state of system 'everything' has size 2, got a value of size 3")));
  EXPECT_THAT([&] { context->get_discrete_state(2); },
              ThrowsMessage<std::out_of_range>(HasSubstr("has 2 discrete state groups, asked for group 2")));
  EXPECT_THAT([&] { context->SetNumericParameter(0, Eigen::Vector2d::Zero()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("parameter 0 of system 'everything' has size 1")));
  EXPECT_THAT([&] { context->get_abstract_state<double>(0); },
              ThrowsMessage<std::logic_error>(HasSubstr(", not a double")));
  test::CountingPassThrough other(2);
  EXPECT_THAT(
      [&] { other.get_input_port(0).FixValue(context.get(), Eigen::Vector2d::Zero()); },
      ThrowsMessage<std::logic_error>(HasSubstr("system 'counting' was given a context of system 'everything'")));
}

TEST(Context, SetDefaultContextRestoresEverythingButFixedInputs) {
  test::CountingPassThrough pass(1);
  auto pass_context = pass.CreateDefaultContext();
  pass.get_input_port(0).FixValue(pass_context.get(), Eigen::VectorXd::Constant(1, 7.0));
  pass_context->SetTime(3.0);
  pass.SetDefaultContext(pass_context.get());
  EXPECT_EQ(pass_context->get_time(), 0.0);
  EXPECT_EQ(pass.get_output_port(0).Eval(*pass_context)[0], 7.0);

  EverythingSystem system;
  auto context = system.CreateDefaultContext();
  context->SetContinuousState(Eigen::Vector2d::Zero());
  context->get_mutable_abstract_state<std::string>(0) = "changed";
  context->get_mutable_scratch<std::string>(0) = "changed";
  system.SetDefaultContext(context.get());
  EXPECT_EQ(context->get_continuous_state(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(context->get_abstract_state<std::string>(0), "model");
  EXPECT_EQ(context->get_scratch<std::string>(0), "scratch");
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 31.0);
}

TEST(Context, OutsideChangesThatReachDerivativesAreCounted) {
  EverythingSystem system;
  auto context = system.CreateDefaultContext();
  const auto version = context->get_derivative_inputs_version();
  context->SetTimeAndContinuousState(1.0, Eigen::Vector2d::Zero());  // the integrator's path
  EXPECT_EQ(context->get_derivative_inputs_version(), version);
  context->SetNumericParameter(0, Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_GT(context->get_derivative_inputs_version(), version);
}

}  // namespace
}  // namespace rcdpr::systems
