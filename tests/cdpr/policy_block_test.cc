#include "cdpr/learning/policy_block.h"

#include <gtest/gtest.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/learning/cdpr_environment.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/allocation_counter.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

// An untrained tension policy carrying the environment's observation scaling: random weights,
// shrunk so that its tensions stay near the middle of their range and the platform near the
// reference for a while.
learning::ActorPolicy TensionPolicy(const CdprConfig& config) {
  learning::Mlp actor({kObservationSize, 16, 16, 4},
                      {learning::Activation::kRelu, learning::Activation::kRelu, learning::Activation::kTanh}, 42);
  actor.mutable_parameters() *= 0.3f;
  learning::ActionBounds bounds(Eigen::VectorXf::Constant(4, 0.5f), Eigen::VectorXf::Constant(4, 2.0f));
  learning::CheckpointMetadata metadata;
  PolicyBlock::StoreScaling(MakeObservationScaling(config.robot, config.trajectory.peak_speed_m_per_s, {}), &metadata);
  return learning::ActorPolicy(std::move(actor), bounds, metadata);
}

ControllerBlocks Deployed(const CdprConfig& config, const learning::ActorPolicy& policy) {
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<PolicyBlock>(policy, CdprModel(config.robot),
                                                 std::vector<PolicyBlock::ActionOutput>{{"tension_command", 0, 4}},
                                                 config.simulation.control_period_s);
  return blocks;
}

// A stand-in for the slider priors of eq. (10): the same sliders for every desired pose.
class ConstantPrior final : public systems::LeafSystem {
 public:
  ConstantPrior() : LeafSystem("prior") {
    DeclareVectorInputPort("desired_pose", 3);
    DeclareVectorOutputPort(
        "slider_command", 4, [](const systems::Context&, Eigen::Ref<Eigen::VectorXd> y) { y.setConstant(0.2); },
        systems::Prerequisites::Nothing());
  }
};

TEST(PolicyBlock, DeployedPolicyReproducesItsTrainingEnvironmentRollout) {
  // An untrained slider policy; computed torque keeps the platform on the reference meanwhile.
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  const double period = config.simulation.control_period_s;
  learning::Mlp actor({kObservationSize, 16, 16, 4},
                      {learning::Activation::kRelu, learning::Activation::kRelu, learning::Activation::kTanh}, 7);
  learning::CheckpointMetadata metadata;
  PolicyBlock::StoreScaling(MakeObservationScaling(config.robot, config.trajectory.peak_speed_m_per_s, {}), &metadata);
  learning::ActorPolicy policy(std::move(actor),
                               learning::ActionBounds(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Constant(4, 0.57f)),
                               metadata);
  // The rollout in the training environment of dA_ls.
  CdprEnvironmentSpec spec;
  spec.agent = Agent::kSlider;
  spec.tension_block = std::make_unique<ComputedTorqueController>(model, config.controller, period);
  spec.prior_block = std::make_unique<ConstantPrior>();
  auto env = MakeCdprEnvironment(config, std::move(spec)).env;
  std::vector<Eigen::VectorXd> actions;
  Eigen::VectorXd observation = env->Reset(11);
  for (bool ended = false; !ended;) {
    Eigen::VectorXd action(4);
    policy.CalcAction(observation, action);
    actions.push_back(action);
    const learning::StepResult& result = env->Step(action);
    ASSERT_FALSE(result.terminated);
    ended = result.truncated;
    observation = result.observation;
  }
  ASSERT_GE(actions.size(), 60u);
  // The same policy as the slider block of the closed loop, same episode seed. The two runs differ
  // in nothing but how the action reaches the slider slot (a hold fed from outside, or the policy
  // block): both without a log and advanced one control period at a time, so that they stop the
  // integrator at the same instants (a log's publish events in one run only, or one long AdvanceTo,
  // would make bit equality rest on how event times happen to coincide).
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<PolicyBlock>(
      policy, model, std::vector<PolicyBlock::ActionOutput>{{"slider_command", 0, 4}}, period);
  blocks.tension = std::make_unique<ComputedTorqueController>(model, config.controller, period);
  ClosedLoopOptions options;
  options.log = false;
  const ClosedLoop loop(config, std::move(blocks), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), 11, Eigen::Vector4d::Zero());
  const systems::OutputPort& command = loop.diagram().GetOutputPort("slider_command");
  for (std::size_t k = 0; k < actions.size(); ++k) {
    // The command held over step k, read at its end: the same, bit for bit.
    simulator.AdvanceTo((k + 1) * period);
    ASSERT_EQ(Eigen::Vector4d(command.Eval(simulator.get_context())), Eigen::Vector4d(actions[k])) << "step " << k;
  }
}

TEST(PolicyBlock, ControlStepsAllocateNothing) {
  const CdprConfig config = test::DefaultConfig();
  ClosedLoopOptions options;
  options.log = false;
  const ClosedLoop loop(config, Deployed(config, TensionPolicy(config)), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), 3, Eigen::Vector4d::Zero());
  simulator.AdvanceTo(0.2);
  int64_t allocations = 0;
  {
    const test::AllocationCounter counter;
    simulator.AdvanceTo(1.0);  // 16 policy updates
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(PolicyBlock, RejectsPoliciesThatDoNotFit) {
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  learning::Mlp actor({kObservationSize, 8, 4}, {learning::Activation::kRelu, learning::Activation::kTanh}, 1);
  const learning::ActorPolicy bare(actor, learning::ActionBounds(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4)));
  EXPECT_THROW(PolicyBlock(bare, model, {{"tension_command", 0, 4}}, 0.05), std::invalid_argument);
  const learning::ActorPolicy policy = TensionPolicy(config);
  EXPECT_THROW(PolicyBlock(policy, model, {{"tension_command", 0, 3}}, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace rcdpr::cdpr
