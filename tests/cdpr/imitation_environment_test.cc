// The rCDPR's imitation pieces: an environment with a teacher beside the learner, the feed-forward
// observation deployed, and the wrench-space loss.
#include "learning/imitation/imitation_environment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/learning/cdpr_environment.h"
#include "cdpr/learning/wrench_space_loss.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

constexpr std::uint64_t kSeed = 5;

std::unique_ptr<systems::System> Teacher(const CdprConfig& config) {
  return std::make_unique<ComputedTorqueController>(CdprModel(config.robot), config.controller,
                                                    config.simulation.control_period_s);
}

CdprEnvironment TauEnvironment(const CdprConfig& config, std::unique_ptr<systems::System> teacher,
                               ObservationVariant observation = ObservationVariant::kEq7) {
  CdprEnvironmentSpec spec;
  spec.agent = Agent::kTau;
  spec.observation = observation;
  spec.teacher_block = std::move(teacher);
  return MakeCdprEnvironment(config, std::move(spec));
}

// One episode driven by the teacher throughout: its observations and labels.
struct TeacherEpisode {
  std::vector<Eigen::VectorXd> observations;  // the first, then after each step
  std::vector<Eigen::VectorXd> labels;
};

TeacherEpisode RunTeacher(const CdprConfig& config) {
  CdprEnvironment environment = TauEnvironment(config, Teacher(config));
  learning::DiagramImitationEnv imitation(environment.env.get());
  TeacherEpisode episode;
  episode.observations.push_back(imitation.Reset(kSeed));
  const Eigen::VectorXd ignored = Eigen::VectorXd::Constant(4, 0.5);
  for (bool ended = false; !ended;) {
    const learning::ImitationStep& step = imitation.Step(ignored, true);
    episode.observations.push_back(step.observation);
    episode.labels.push_back(step.teacher_action);
    EXPECT_FALSE(step.terminated);
    ended = step.truncated;
  }
  return episode;
}

TEST(ImitationEnvironment, LabelsAreTheTensionsTheTeacherCommandsInItsOwnClosedLoop) {
  const CdprConfig config = test::DefaultConfig();
  const TeacherEpisode episode = RunTeacher(config);
  ASSERT_GE(episode.labels.size(), 60u);
  // The teacher as pi1-slot tension block of a plain closed loop, the same reference and noise:
  // advanced one control period at a time (as the environment is), its held command at the end of
  // step k is label k.
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = Teacher(config);
  ClosedLoopOptions options;
  options.log = false;
  const ClosedLoop loop(config, std::move(blocks), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), kSeed, Eigen::Vector4d::Zero());
  const systems::System& teacher = *loop.tension_block();
  const double period = config.simulation.control_period_s;
  for (std::size_t k = 0; k < episode.labels.size(); ++k) {
    simulator.AdvanceTo((k + 1) * period);
    const systems::Context& context = loop.diagram().GetSubsystemContext(teacher, simulator.get_context());
    ASSERT_EQ(Eigen::Vector4d(teacher.get_output_port(0).Eval(context)), Eigen::Vector4d(episode.labels[k]))
        << "step " << k;
  }
}

TEST(ImitationEnvironment, ReplayingTheLabelsAsActionsRetracesTheTeachersEpisode) {
  const CdprConfig config = test::DefaultConfig();
  const TeacherEpisode episode = RunTeacher(config);
  // The learner's own actions drive the slot when the teacher does not: the labels, replayed.
  CdprEnvironment environment = TauEnvironment(config, Teacher(config));
  learning::DiagramImitationEnv imitation(environment.env.get());
  ASSERT_EQ(imitation.Reset(kSeed), episode.observations[0]);
  for (std::size_t k = 0; k < episode.labels.size(); ++k) {
    const learning::ImitationStep& step = imitation.Step(episode.labels[k], false);
    ASSERT_EQ(step.observation, episode.observations[k + 1]) << "step " << k;
    // The teacher still labels the states it did not drive, and they are its own states here.
    ASSERT_EQ(step.teacher_action, episode.labels[k]) << "step " << k;
  }
  // Without a teacher, the plain environment of the same actions: the same again.
  CdprEnvironment plain = TauEnvironment(config, nullptr);
  ASSERT_EQ(plain.env->Reset(kSeed), episode.observations[0]);
  for (std::size_t k = 0; k < episode.labels.size(); ++k) {
    ASSERT_EQ(plain.env->Step(episode.labels[k]).observation, episode.observations[k + 1]) << "step " << k;
  }
}

TEST(ImitationEnvironment, ATeacherWithoutAFourVectorOutputIsRefused) {
  const CdprConfig config = test::DefaultConfig();
  auto teacher = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector3d::Zero());
  teacher->set_name("three");
  EXPECT_THAT(
      [&] { TauEnvironment(config, std::move(teacher)); },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("teacher 'three' must have a 4-vector")));
  CdprEnvironmentSpec spec;
  spec.agent = Agent::kEndToEnd;
  spec.teacher_block = Teacher(config);
  EXPECT_THROW(MakeCdprEnvironment(config, std::move(spec)), std::invalid_argument);
}

TEST(FeedForwardObservation, AppendsTheDesiredAccelerationAndDeploysBitForBit) {
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  const double period = config.simulation.control_period_s;
  ObservationScales scales;
  const ObservationScaling scaling = MakeObservationScaling(config.robot, config.trajectory.peak_speed_m_per_s, scales,
                                                            ObservationVariant::kFeedForward);
  ASSERT_EQ(scaling.offset.size(), 25);
  learning::Mlp actor({25, 16, 16, 4},
                      {learning::Activation::kRelu, learning::Activation::kRelu, learning::Activation::kTanh}, 9);
  actor.mutable_parameters() *= 0.3f;
  learning::CheckpointMetadata metadata;
  PolicyBlock::StoreScaling(scaling, &metadata);
  EXPECT_EQ(metadata.strings.at("observation"), "feedforward");
  learning::ActorPolicy policy(
      std::move(actor), learning::ActionBounds(Eigen::VectorXf::Constant(4, 0.5f), Eigen::VectorXf::Constant(4, 2.0f)),
      metadata);
  EXPECT_EQ(PolicyBlock::ScalingOf(policy).variant, ObservationVariant::kFeedForward);

  CdprEnvironment environment = TauEnvironment(config, nullptr, ObservationVariant::kFeedForward);
  std::vector<Eigen::VectorXd> actions;
  Eigen::VectorXd observation = environment.env->Reset(kSeed);
  ASSERT_EQ(observation.size(), 25);
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd action(4);
    policy.CalcAction(observation, action);
    actions.push_back(action);
    observation = environment.env->Step(action).observation;
  }
  // The deployed policy block reads "desired_acceleration" and acts as in training.
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<PolicyBlock>(
      policy, model, std::vector<PolicyBlock::ActionOutput>{{"tension_command", 0, 4}}, period);
  ASSERT_EQ(blocks.tension->GetInputPort("desired_acceleration").size(), 3);
  ClosedLoopOptions options;
  options.log = false;
  const ClosedLoop loop(config, std::move(blocks), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), kSeed, Eigen::Vector4d::Zero());
  const systems::System& block = *loop.tension_block();
  const systems::OutputPort& acceleration = loop.diagram().GetOutputPort("desired_acceleration");
  for (std::size_t k = 0; k < actions.size(); ++k) {
    simulator.AdvanceTo((k + 1) * period);
    const systems::Context& context = loop.diagram().GetSubsystemContext(block, simulator.get_context());
    ASSERT_EQ(Eigen::Vector4d(block.get_output_port(0).Eval(context)), Eigen::Vector4d(actions[k])) << "step " << k;
  }
  // The last three entries are x_d'' over its scales.
  const Eigen::Vector3d expected =
      acceleration.Eval(simulator.get_context())
          .cwiseQuotient(Eigen::Vector3d(scales.acceleration_scale_m_per_s2, scales.acceleration_scale_m_per_s2,
                                         scales.angular_acceleration_scale_rad_per_s2));
  EXPECT_LT((observation.tail<3>() - expected).norm(), 1e-6 * (1.0 + expected.norm()));
  EXPECT_GT(expected.head<2>().norm(), 0.0);
}

TEST(WrenchSpaceLoss, IsTheComplianceWeightedWrenchErrorAndItsGradient) {
  const CdprConfig config = test::DefaultConfig();
  const CdprModel model(config.robot);
  const ObservationScaling scaling = MakeObservationScaling(config.robot, config.trajectory.peak_speed_m_per_s, {});
  const double null_weight = 0.01;
  const WrenchSpaceLoss loss(model, scaling, config.controller, null_weight);
  EXPECT_EQ(loss.name(), "wrench");
  // Static compliance of computed torque: a wrench error dw leaves (M Kp)^-1 dw.
  const double m = config.robot.mass_kg, inertia = config.robot.inertia_kg_m2;
  const Eigen::Vector3d& kp = config.controller.position_gain_per_s2;
  EXPECT_NEAR(loss.compliance()[0], 1.0 / (m * kp[0]), 1e-15);
  EXPECT_NEAR(loss.compliance()[2], 1.0 / (inertia * kp[2]), 1e-12);
  // An observation at a pose and sliders of our choosing.
  const Eigen::Vector3d pose(0.41, 0.47, 0.03);
  const Eigen::Vector4d sliders(0.1, 0.2, 0.05, 0.3);
  ObservationInputs inputs;
  inputs.measured_pose = pose;
  inputs.measured_velocity.setZero();
  inputs.desired_pose = pose;
  inputs.desired_velocity.setZero();
  inputs.realized_tensions.setConstant(1.0);
  inputs.realized_sliders = sliders;
  Eigen::VectorXd observation(kObservationSize);
  CalcObservation(model, scaling, inputs, observation);
  Eigen::MatrixXd metric(4, 4);
  loss.CalcMetric(observation, metric);
  // The loss by its definition, on the robot's pulling map at that pose: ||S P d||^2 + (w |d|)^2.
  const PullingMap p = model.CalcPullingMap(pose, sliders);
  const Eigen::Vector3d s(1.0 / (m * kp[0]), 1.0 / (m * kp[1]), 1.0 / (inertia * kp[2]));
  const auto definition = [&](const Eigen::Vector4d& d) {
    return (s.asDiagonal() * (p * d)).squaredNorm() + null_weight * null_weight * d.squaredNorm();
  };
  const Eigen::Vector4d d(0.03, -0.02, 0.05, 0.01);
  EXPECT_NEAR(d.dot(metric * d), definition(d), 1e-12 * definition(d));
  // The gradient 2 W d against central differences of the definition.
  const Eigen::Vector4d gradient = 2.0 * metric * d;
  for (int i = 0; i < 4; ++i) {
    const double h = 1e-6;
    const Eigen::Vector4d step = h * Eigen::Vector4d::Unit(i);
    const double numeric = (definition(d + step) - definition(d - step)) / (2.0 * h);
    EXPECT_NEAR(gradient[i], numeric, 1e-6 * gradient.norm()) << "entry " << i;
  }
  // Along P's null vector the pose does not move: only the small null weight is left.
  const Eigen::Vector4d null = CalcNullVector(p).normalized();
  EXPECT_NEAR(null.dot(metric * null), null_weight * null_weight, 1e-12);
  EXPECT_THROW(WrenchSpaceLoss(model, scaling, config.controller, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace rcdpr::cdpr
