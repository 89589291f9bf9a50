// The true robot beside the model: the "true_robot" section, and the closed loop it builds.
#include "cdpr/model/robot_deviations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/config/cdpr_config.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/sequence_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;

std::string ShippedConfigText() {
  std::ifstream file(test::ConfigPath("default.yaml"));
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

CdprConfig WithTrueRobot(const std::string& section) {
  return ReadCdprConfig(systems::ConfigFile::Parse(ShippedConfigText() + "true_robot:\n" + section, "true.yaml"));
}

std::string TrueRobotErrorOf(const std::string& section) {
  try {
    WithTrueRobot(section);
  } catch (const systems::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotDeviations, TheSectionIsOptionalAndItsFieldsToo) {
  EXPECT_TRUE(test::DefaultConfig().true_robot.IsNominal());
  const CdprConfig config = WithTrueRobot(
      "  mass_scale: 1.3\n  actuator_time_constant_s: 0.02\n  measurement_delay_s: 0.005\n"
      "  cables:\n    - {rail_offset_m: [0.005, 0]}\n    - {}\n    - {attachment_offset_m: [0, -0.002]}\n    - {}\n");
  const RobotDeviations& d = config.true_robot;
  EXPECT_EQ(d.mass_scale, 1.3);
  EXPECT_EQ(d.inertia_scale, 1.0);
  EXPECT_EQ(d.actuator_time_constant_s, 0.02);
  EXPECT_EQ(d.rail_offsets_m[0], Eigen::Vector2d(0.005, 0.0));
  EXPECT_EQ(d.attachment_offsets_m[2], Eigen::Vector2d(0.0, -0.002));
  EXPECT_TRUE(d.ChangesParameters() && d.HasActuatorDynamics() && d.HasMeasurementDelay());
  EXPECT_FALSE(d.HasElasticCables());
  const CdprParameters truth = TrueParameters(config.robot, d);
  EXPECT_DOUBLE_EQ(truth.mass_kg, 1.3 * config.robot.mass_kg);
  EXPECT_EQ(truth.cables[0].rail_origin_m, config.robot.cables[0].rail_origin_m + Eigen::Vector2d(0.005, 0.0));
  EXPECT_EQ(truth.inertia_kg_m2, config.robot.inertia_kg_m2);
  EXPECT_TRUE(WithTrueRobot("  mass_scale: 1.0\n").true_robot.IsNominal());
}

TEST(RobotDeviations, ErrorsNameTheField) {
  EXPECT_THAT(TrueRobotErrorOf("  mass_scale: 0\n"),
              HasSubstr("field 'true_robot.mass_scale': expected a scale in (0, 100]"));
  EXPECT_THAT(TrueRobotErrorOf("  actuator_delay_s: 0.0015\n"),
              HasSubstr("field 'true_robot.actuator_delay_s': expected a delay in [0, 10] s that is a whole multiple "
                        "of simulation.dynamics_period_s"));
  EXPECT_THAT(TrueRobotErrorOf("  cable_axial_stiffness_n: 1000\n"),
              HasSubstr("field 'true_robot.winch_mass_kg': expected a winch mass > 0 kg for elastic cables"));
  EXPECT_THAT(TrueRobotErrorOf("  masss_scale: 1\n"), HasSubstr("masss_scale"));
  EXPECT_THAT(TrueRobotErrorOf("  cables: [{}]\n"), HasSubstr("a list of 4 cables, in the order of robot.cables"));
  EXPECT_THAT(TrueRobotErrorOf("  cables:\n    - {rail_offset_m: [0.2, 0]}\n    - {}\n    - {}\n    - {}\n"),
              HasSubstr("offsets of at most 0.1 m per coordinate"));
}

// Without deviations the closed loop is the one it always was: the same subsystems, no more.
TEST(RobotDeviations, ANominalTrueRobotAddsNoBlock) {
  CdprConfig config = test::DefaultConfig();
  const auto count = [](const CdprConfig& c) {
    ControllerBlocks blocks;
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.tension = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.7));
    blocks.tension->set_name("held_tensions");
    return ClosedLoop(c, std::move(blocks)).diagram().num_subsystems();
  };
  const int nominal = count(config);
  config.true_robot.mass_scale = 1.2;  // a parameter error changes blocks, adds none
  EXPECT_EQ(count(config), nominal);
  config.true_robot.actuator_time_constant_s = 0.01;
  config.true_robot.actuator_delay_s = 0.003;
  config.true_robot.measurement_delay_s = 0.002;
  EXPECT_EQ(count(config), nominal + 4);
}

// The run of a closed loop whose tension block plays `commands` (one per control period) with
// the sliders at 0, without noise, for `duration_s`; its log.
systems::VectorLog RunOpenTensions(const CdprConfig& config, const std::vector<Eigen::VectorXd>& commands,
                                   double duration_s) {
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<systems::SequenceSource>("tension_command", commands,
                                                             config.simulation.control_period_s, commands.front());
  ClosedLoopOptions options;
  options.measurement_noise = false;
  const ClosedLoop loop(config, std::move(blocks), options);
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  loop.PrepareEpisode(&simulator.get_mutable_context(), 2, Eigen::Vector4d::Zero());
  simulator.AdvanceTo(duration_s);
  return loop.GetLog(simulator.get_context());
}

std::vector<Eigen::VectorXd> StepCommands(double before, double after, int steps) {
  std::vector<Eigen::VectorXd> commands(steps, Eigen::VectorXd(Eigen::Vector4d::Constant(after)));
  commands[0] = Eigen::Vector4d::Constant(before);
  return commands;
}

// A command step at t = 50 ms through a 20 ms pure delay: the applied tensions (the log's tau)
// take the new value exactly 20 ms later, at 70 ms (the log samples an instant before its
// updates, so it shows the new value from 80 ms; and the first command, there before t = 0, from
// the 20 ms sample on).
TEST(RobotDeviations, AnActuatorDelayShiftsTheTensionsByExactlyItsSteps) {
  CdprConfig config = test::DefaultConfig();
  config.true_robot.actuator_delay_s = 0.02;
  const systems::VectorLog log = RunOpenTensions(config, StepCommands(0.6, 0.9, 4), 0.15);
  const int tau1 = ClosedLoop::LogRow("tau1");
  for (int k = 0; k < log.num_samples(); ++k) {
    const double t = log.sample_times()[k];
    const double expected = t > 0.07 + 1e-9 ? 0.9 : (t >= 0.02 - 1e-9 ? 0.6 : config.robot.tension_min_n);
    EXPECT_EQ(log.data()(tau1, k), expected) << "t = " << t;
  }
}

// A command of 0.6 N, then 0.9 N from t = 50 ms, through a 30 ms first-order lag that starts at
// tension_min (0.5 N): the applied tensions follow 0.6 + (0.5 - 0.6) exp(-t / 0.03) until the
// step and 0.9 + (y(0.05) - 0.9) exp(-(t - 0.05) / 0.03) after it, to CVODE's tolerance.
TEST(RobotDeviations, AnActuatorLagFollowsTheExponential) {
  CdprConfig config = test::DefaultConfig();
  config.true_robot.actuator_time_constant_s = 0.03;
  const systems::VectorLog log = RunOpenTensions(config, StepCommands(0.6, 0.9, 6), 0.25);
  const int tau1 = ClosedLoop::LogRow("tau1");
  const double tau_min = config.robot.tension_min_n;
  const double at_step = 0.6 + (tau_min - 0.6) * std::exp(-0.05 / 0.03);
  for (int k = 0; k < log.num_samples(); ++k) {
    const double t = log.sample_times()[k];
    const double expected =
        t <= 0.05 ? 0.6 + (tau_min - 0.6) * std::exp(-t / 0.03) : 0.9 + (at_step - 0.9) * std::exp(-(t - 0.05) / 0.03);
    EXPECT_NEAR(log.data()(tau1, k), expected, 2e-6) << "t = " << t;
  }
}

// A 20 ms measurement delay, noise off: the measured pose is the true pose of 20 ms ago, exactly
// (the log samples every 10 ms, so both are logged; the noise block passes a channel without
// noise through).
// RK4 on y' = -y / T multiplies y by R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 per step, z = -h / T:
// |R| < 1 up to h / T = 2.785. A lag faster than h / 2.5 is refused for RK4, naming the field and
// the way out; CVODE's BDF takes it.
TEST(RobotDeviations, RungeKuttaIsRefusedForLagsBeyondItsStabilityLimit) {
  const auto amplification = [](double z) { return 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24; };
  EXPECT_LT(std::abs(amplification(-2.5)), 1.0);
  EXPECT_LT(std::abs(amplification(-2.78)), 1.0);
  EXPECT_GT(std::abs(amplification(-2.8)), 1.0);
  CdprConfig config = test::DefaultConfig();
  config.true_robot.actuator_time_constant_s = 0.0004;  // h / T = 2.5
  EXPECT_EQ(FindIntegratorProblem(config), "");
  config.true_robot.actuator_time_constant_s = 0.00039;
  EXPECT_THAT(
      FindIntegratorProblem(config),
      HasSubstr("an actuator lag of 0.00039 s needs simulation.integrator cvode-bdf (rk4 at 0.001 s is "
                "stable for time constants above 0.000359712 s), or a time constant of at least 0.0004 s, or none"));
  EXPECT_THAT(TrueRobotErrorOf("  actuator_time_constant_s: 0.0001\n"),
              HasSubstr("field 'true_robot.actuator_time_constant_s': expected an actuator lag of 0.0001 s needs"));
  config.simulation.integrator.type = systems::IntegratorType::kCvodeBdf;
  EXPECT_EQ(FindIntegratorProblem(config), "");
}

// The simulated platform, not only the configured one: a true robot scaled far lighter is refused
// where every closed loop is built (a configuration made in code, a randomised draw), as the robot
// section is on reading.
TEST(RobotDeviations, RungeKuttaIsRefusedForAPlatformTooLightForItsDamping) {
  CdprConfig config = test::DefaultConfig();
  config.true_robot.mass_scale = 0.005;  // 0.5 g: h c / m = 2, within RK4's bound of 2.5
  EXPECT_EQ(FindIntegratorProblem(config), "");
  config.true_robot.mass_scale = 0.001;
  EXPECT_THAT(FindIntegratorProblem(config),
              HasSubstr("the simulated platform's mass_kg (true_robot's scales applied): expected a mass of at least "
                        "0.0004 kg"));
  EXPECT_THAT(
      [&] {
        ControllerBlocks blocks;
        blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
        blocks.tension = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.7));
        ClosedLoop loop(config, std::move(blocks));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("ClosedLoop: the simulated platform's mass_kg")));
  EXPECT_THAT(TrueRobotErrorOf("  inertia_scale: 0.001\n"),
              HasSubstr("field 'true_robot.inertia_scale': expected a simulated platform with an inertia of at least "
                        "4e-06 kg m^2"));
  config.simulation.integrator.type = systems::IntegratorType::kCvodeBdf;
  EXPECT_EQ(FindIntegratorProblem(config), "");
}

TEST(RobotDeviations, AMeasurementDelayShowsThePoseOfItsDelayAgo) {
  CdprConfig config = test::DefaultConfig();
  config.true_robot.measurement_delay_s = 0.02;
  const systems::VectorLog log = RunOpenTensions(config, StepCommands(0.8, 0.6, 8), 0.35);
  const int x = ClosedLoop::LogRow("x"), x_m = ClosedLoop::LogRow("x_m"), y = ClosedLoop::LogRow("y"),
            y_m = ClosedLoop::LogRow("y_m");
  ASSERT_NEAR(log.sample_times()[2] - log.sample_times()[0], 0.02, 1e-12);
  for (int k = 2; k < log.num_samples(); ++k) {
    EXPECT_EQ(log.data()(x_m, k), log.data()(x, k - 2)) << "t = " << log.sample_times()[k];
    EXPECT_EQ(log.data()(y_m, k), log.data()(y, k - 2)) << "t = " << log.sample_times()[k];
  }
  // The platform does move: the check is not of a platform at rest.
  EXPECT_GT(std::abs(log.data()(x, log.num_samples() - 1) - log.data()(x, 5)), 1e-3);
}

// The plant's parameters are the true robot's, the loop's model the nominal one.
TEST(RobotDeviations, ThePlantIsTheTrueRobotAndTheModelTheNominal) {
  CdprConfig config = test::DefaultConfig();
  config.true_robot.mass_scale = 1.5;
  config.true_robot.rail_offsets_m[1] = Eigen::Vector2d(0.0, 0.004);
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.7));
  blocks.tension->set_name("held_tensions");
  const ClosedLoop loop(config, std::move(blocks));
  EXPECT_DOUBLE_EQ(loop.plant().model().parameters().mass_kg, 1.5 * config.robot.mass_kg);
  EXPECT_EQ(loop.model().parameters().mass_kg, config.robot.mass_kg);
  EXPECT_EQ(loop.plant().model().parameters().cables[1].rail_origin_m,
            config.robot.cables[1].rail_origin_m + Eigen::Vector2d(0.0, 0.004));
}

}  // namespace
}  // namespace rcdpr::cdpr
