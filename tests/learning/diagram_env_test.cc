#include "learning/environments/diagram_env.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/diagram_builder.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/pass_through.h"
#include "tests/test_utilities/counting_system.h"

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// x' = u: an integrator whose state is the observation and whose reward is -x.
class Integrator final : public systems::LeafSystem {
 public:
  Integrator() : LeafSystem("integrator") {
    DeclareVectorInputPort("u", 1);
    DeclareContinuousState(1);
    DeclareVectorOutputPort(
        "x", 1, [](const systems::Context& c, Eigen::Ref<Eigen::VectorXd> y) { y = c.get_continuous_state(); },
        systems::Prerequisites::ContinuousState());
  }
  void DoCalcTimeDerivatives(const systems::Context& c, Eigen::Ref<Eigen::VectorXd> d) const override {
    d = get_input_port(0).Eval(c);
  }
};

std::unique_ptr<diagrams::Diagram> IntegratorDiagram() {
  diagrams::DiagramBuilder builder;
  auto* plant = builder.AddSystem<Integrator>();
  auto* negate = builder.AddSystem<systems::Gain>(-1.0, 1);
  builder.Connect(*plant, *negate);
  builder.ExportInput(plant->get_input_port(0), "action");
  builder.ExportOutput(plant->get_output_port(0), "observation");
  builder.ExportOutput(negate->get_output_port(0), "reward");
  return builder.Build("integrator_env");
}

DiagramEnv::Hooks Hooks(int steps) {
  DiagramEnv::Hooks hooks;
  // The hooks reach the subsystems through the diagram they are given.
  hooks.reset = [](const diagrams::Diagram& diagram, systems::Context* root, std::uint64_t seed) {
    const systems::System& integrator = diagram.GetSubsystemByName("integrator");
    diagram.GetMutableSubsystemContext(integrator, root).SetContinuousState(Eigen::VectorXd::Constant(1, 0.1 * seed));
  };
  hooks.terminated = [](const diagrams::Diagram&, const systems::Context& root) {
    return root.get_continuous_state()[0] > 1.0;
  };
  hooks.truncated = [steps](const diagrams::Diagram&, const systems::Context&, int step) { return step >= steps; };
  return hooks;
}

TEST(DiagramEnv, HoldsTheClippedActionForOnePeriod) {
  systems::IntegratorConfig rk4;
  rk4.type = systems::IntegratorType::kRungeKutta4;
  DiagramEnv env(IntegratorDiagram(), 0.5, rk4, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0),
                 Hooks(3));
  EXPECT_DOUBLE_EQ(env.Reset(2)[0], 0.2);
  const StepResult& first = env.Step(Eigen::VectorXd::Constant(1, 0.4));
  EXPECT_NEAR(first.observation[0], 0.2 + 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(first.reward, -0.4, 1e-12);  // read after the step: -x(t + 1), not -x(t) = -0.2
  EXPECT_FALSE(first.terminated || first.truncated);
  const StepResult& second = env.Step(Eigen::VectorXd::Constant(1, -5.0));  // clipped to -1
  EXPECT_NEAR(second.observation[0], 0.4 - 0.5, 1e-12);
  EXPECT_TRUE(env.Step(Eigen::VectorXd::Constant(1, 0.0)).truncated);
  EXPECT_DOUBLE_EQ(env.Reset(2)[0], 0.2);  // a reset restores time and state
  EXPECT_NEAR(env.context().get_time(), 0.0, 0.0);
}

TEST(DiagramEnv, TerminatesWhenTheHookSaysSo) {
  DiagramEnv env(IntegratorDiagram(), 1.0, {}, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0),
                 Hooks(100));
  env.Reset(5);
  const StepResult& result = env.Step(Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_TRUE(result.terminated);
  EXPECT_FALSE(result.truncated);
}

TEST(DiagramEnv, RejectsDiagramsWithoutTheMdpPorts) {
  diagrams::DiagramBuilder builder;
  auto* pass = builder.AddSystem<systems::PassThrough>(2);
  builder.ExportInput(pass->get_input_port(0), "action");
  builder.ExportOutput(pass->get_output_port(0), "observation");
  EXPECT_THAT(
      [&] {
        DiagramEnv env(builder.Build("no_reward"), 0.1, {}, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                       Hooks(1));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("system 'no_reward' has no output port 'reward'")));
}

}  // namespace
}  // namespace rcdpr::learning
