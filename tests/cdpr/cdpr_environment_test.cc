#include "cdpr/learning/cdpr_environment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

// A stand-in for the slider priors: the same sliders for every desired pose.
class ConstantPrior final : public systems::LeafSystem {
 public:
  explicit ConstantPrior(const Eigen::Vector4d& sliders) : LeafSystem("prior") {
    DeclareVectorInputPort("desired_pose", 3);
    DeclareVectorOutputPort(
        "slider_command", 4, [sliders](const systems::Context&, Eigen::Ref<Eigen::VectorXd> y) { y = sliders; },
        systems::Prerequisites::Nothing());
  }
};

CdprEnvironmentSpec Spec(Agent agent, const CdprConfig& config) {
  CdprEnvironmentSpec spec;
  spec.agent = agent;
  const CdprModel model(config.robot);
  if (agent == Agent::kSlider) {
    spec.tension_block =
        std::make_unique<ComputedTorqueController>(model, config.controller, config.simulation.control_period_s);
    // Sliders at 0: the fixed robot, on which every reference keeps kappa above trajectory.kappa_margin.
    spec.prior_block = std::make_unique<ConstantPrior>(Eigen::Vector4d::Zero());
  }
  if (agent == Agent::kTension)
    spec.slider_block = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  return spec;
}

TEST(CdprEnvironment, HasTheAgentsActionSpace) {
  const CdprConfig config = test::DefaultConfig();
  for (const auto& [agent, size] : std::vector<std::pair<Agent, int>>{
           {Agent::kTau, 4}, {Agent::kEndToEnd, 8}, {Agent::kSlider, 4}, {Agent::kTension, 4}}) {
    const auto env = MakeCdprEnvironment(config, Spec(agent, config)).env;
    EXPECT_EQ(env->observation_size(), kObservationSize);
    ASSERT_EQ(env->action_size(), size) << AgentName(agent);
    const bool sliders_first = agent == Agent::kEndToEnd || agent == Agent::kSlider;
    EXPECT_EQ(env->action_low()[0], sliders_first ? 0.0 : 0.5);
    EXPECT_EQ(env->action_high()[size - 1], agent == Agent::kSlider ? 0.57 : 2.0);
  }
  EXPECT_THROW(ParseAgent("critic"), std::invalid_argument);
}

TEST(CdprEnvironment, ResetsDeterministicallyFromTheSeed) {
  const CdprConfig config = test::DefaultConfig();
  auto env = MakeCdprEnvironment(config, Spec(Agent::kTau, config)).env;
  const Eigen::VectorXd first = env->Reset(7);
  env->Step(Eigen::Vector4d::Constant(0.7));
  EXPECT_EQ(env->Reset(7), first);
  EXPECT_NE(env->Reset(8), first);
}

TEST(CdprEnvironment, TruncatesWhenTheReferenceEnds) {
  const CdprConfig config = test::DefaultConfig();
  // Sliders held at the prior (0, where the reference generator guarantees kappa > 0.3; with
  // sliders at 0.1 some references pass where computed torque tracks to 2-17 mm only) while
  // computed torque tracks: the episode lasts the whole reference.
  auto environment = MakeCdprEnvironment(config, Spec(Agent::kSlider, config));
  auto& env = environment.env;
  env->Reset(3);
  int steps = 0;
  bool ended = false;
  double last_reward = 0.0;
  while (!ended) {
    const learning::StepResult& result = env->Step(Eigen::Vector4d::Zero());
    ASSERT_FALSE(result.terminated) << "step " << steps;
    ended = result.truncated;
    last_reward = result.reward;
    ++steps;
  }
  // The episode lasts exactly the reference a closed loop draws for the seed, in control periods.
  const ClosedLoop probe(config, ControllerBlocks{}, {true, false});
  auto probe_context = probe.diagram().CreateDefaultContext();
  probe.PrepareEpisode(probe_context.get(), 3, Eigen::Vector4d::Zero());
  const double duration_s = probe.GetDuration(*probe_context);
  EXPECT_GT(duration_s, 3.0);
  EXPECT_EQ(steps, static_cast<int>(std::ceil(duration_s / config.simulation.control_period_s - 1e-9)));
  // Sliders at the prior: only the kappa and lambda terms of eq. (10) remain.
  EXPECT_LT(last_reward, 0.0);
  EXPECT_GT(last_reward, -0.2);
  // Computed torque tracked throughout; the tracking tap saw every step.
  EXPECT_EQ(environment.tracking->steps, steps);
  EXPECT_GT(environment.tracking->RmseMm(), 0.0);
  EXPECT_LT(environment.tracking->RmseMm(), 2.0);
}

TEST(CdprEnvironment, TerminatesWhenThePlatformStraysFromTheReference) {
  const CdprConfig config = test::DefaultConfig();
  auto env = MakeCdprEnvironment(config, Spec(Agent::kTau, config)).env;
  env->Reset(1);
  bool terminated = false;
  for (int step = 0; step < 100 && !terminated; ++step) {
    terminated = env->Step(Eigen::Vector4d(2.0, 0.5, 0.5, 0.5)).terminated;
  }
  EXPECT_TRUE(terminated);
}

TEST(CdprEnvironment, NeedsItsBlocks) {
  const CdprConfig config = test::DefaultConfig();
  CdprEnvironmentSpec spec;
  spec.agent = Agent::kSlider;
  EXPECT_THAT([&] { MakeCdprEnvironment(config, std::move(spec)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("agent 'slider' needs a tension block and a prior block")));
}

}  // namespace
}  // namespace rcdpr::cdpr
