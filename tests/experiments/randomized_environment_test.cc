#include "experiments/training/randomized_environment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/training/agent_environment.h"
#include "systems/config/config_file.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;

ExperimentConfig RandomizedConfig() {
  return LoadExperimentConfig(std::string(RCDPR_SOURCE_DIR) + "/examples/config/randomized.yaml");
}

// randomized.yaml is default.yaml with the domain randomisation (and its own header comment).
TEST(DomainRandomization, TheShippedConfigurationIsTheDefaultOneRandomized) {
  const ExperimentConfig randomized = RandomizedConfig();
  const DomainRandomization& d = randomized.learning.domain_randomization;
  ASSERT_EQ(d.ranges.size(), 6u);
  EXPECT_EQ(d.ranges[0].field, "mass_scale");
  EXPECT_EQ(d.ranges[0].low, 0.7);
  EXPECT_EQ(d.ranges[0].high, 1.3);
  const ExperimentConfig& nominal = test::ShippedExperimentConfig();
  EXPECT_FALSE(nominal.learning.domain_randomization.Enabled());
  EXPECT_EQ(randomized.cdpr.robot.mass_kg, nominal.cdpr.robot.mass_kg);
  EXPECT_EQ(randomized.learning.first_evaluation_seed, nominal.learning.first_evaluation_seed);
}

TEST(DomainRandomization, DrawsAreUniformInTheirRangesAndOfTheSeedAlone) {
  const ExperimentConfig config = RandomizedConfig();
  const DomainRandomization& d = config.learning.domain_randomization;
  const double dt = config.cdpr.simulation.dynamics_period_s;
  double mass_sum = 0.0;
  int low_half = 0;
  const int draws = 4000;
  for (std::uint64_t seed = 0; seed < draws; ++seed) {
    const cdpr::RobotDeviations r = DrawDeviations(d, {}, dt, seed);
    EXPECT_GE(r.mass_scale, 0.7);
    EXPECT_LT(r.mass_scale, 1.3);
    mass_sum += r.mass_scale;
    low_half += r.actuator_time_constant_s < 0.0255;
    EXPECT_NEAR(r.actuator_delay_s / dt, std::round(r.actuator_delay_s / dt), 1e-9);  // whole periods
    EXPECT_LE(r.actuator_delay_s, 0.02 + 1e-12);
    for (int i = 0; i < cdpr::kNumCables; ++i) EXPECT_LE(r.rail_offsets_m[i].norm(), 0.01 + 1e-15);
    EXPECT_TRUE(r.attachment_offsets_m[0].isZero(0.0));
    EXPECT_EQ(r.cables.axial_stiffness_n, 0.0);  // not randomised: rigid
  }
  // Uniform on [0.7, 1.3]: mean 1, SD of the mean 0.6 / sqrt(12 * 4000) = 0.0027.
  EXPECT_NEAR(mass_sum / draws, 1.0, 0.011);
  EXPECT_NEAR(low_half, draws / 2.0, 130);  // binomial SD 32
  const cdpr::RobotDeviations a = DrawDeviations(d, {}, dt, 17), b = DrawDeviations(d, {}, dt, 17);
  EXPECT_EQ(a.mass_scale, b.mass_scale);
  EXPECT_EQ(a.rail_offsets_m[3], b.rail_offsets_m[3]);
  EXPECT_NE(DrawDeviations(d, {}, dt, 18).mass_scale, a.mass_scale);
  // On top of a base: fields not randomised keep the base's values.
  cdpr::RobotDeviations base;
  base.inertia_scale = 1.5;
  EXPECT_EQ(DrawDeviations(d, base, dt, 17).inertia_scale, 1.5);
}

TEST(DomainRandomization, BadRangesAreNamed) {
  const auto fails = [](const std::string& section, const std::string& message) {
    const std::string text = "learning:\n  domain_randomization:\n" + section;
    const systems::ConfigFile file = systems::ConfigFile::Parse(text, "dr.yaml");
    EXPECT_THAT([&] { ReadDomainRandomization(file.Section("learning")); },
                testing::ThrowsMessage<systems::ConfigError>(HasSubstr(message)))
        << section;
  };
  fails("    colour: [0, 1]\n", "field 'learning.domain_randomization.colour': expected a field of true_robot");
  fails("    mass_scale: [1.3, 0.7]\n", "a range [low, high] of finite numbers with low <= high");
  fails("    mass_scale: [1.3]\n", "mass_scale");
  const cdpr::CdprConfig& robot = test::ShippedExperimentConfig().cdpr;
  EXPECT_EQ(FindRandomizationProblem(robot, {{{"mass_scale", 0.7, 1.3}, {"actuator_delay_s", 0.0, 0.02}}}), "");
  EXPECT_THAT(FindRandomizationProblem(robot, {{{"mass_scale", 0.0, 1.3}}}),
              HasSubstr("every draw is a valid true robot, but at mass_scale = 0: true_robot.mass_scale"));
  EXPECT_THAT(FindRandomizationProblem(robot, {{{"cable_axial_stiffness_n", 1e3, 1e4}}}),
              HasSubstr("true_robot.winch_mass_kg"));
  // Time constants as small as one likes come with a range from 0: RK4 needs at least h / 2.5.
  EXPECT_THAT(FindRandomizationProblem(robot, {{{"actuator_time_constant_s", 0.0, 0.05}}}),
              HasSubstr("actuator_time_constant_s draws from 0 up: an actuator lag of 1e-12 s needs"));
  EXPECT_EQ(FindRandomizationProblem(robot, {{{"actuator_time_constant_s", 0.0004, 0.05}}}), "");
}

// Episodes of the randomised environment: each seed its own robot, the same seed the same episode,
// every value finite, and the tracking summed over the rebuilt environments.
TEST(RandomizedAgentEnvironment, EachSeedIsItsOwnRobotAndEpisode) {
  const ExperimentConfig config = RandomizedConfig();
  RandomizedAgentEnvironment env(config, cdpr::Agent::kTau, "");
  EXPECT_EQ(env.observation_size(), cdpr::kObservationSize);
  const Eigen::VectorXd middle = 0.5 * (env.action_low() + env.action_high());
  long steps = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Eigen::VectorXd first = env.Reset(seed);
    ASSERT_TRUE(first.allFinite()) << seed;
    EXPECT_EQ(env.robot().mass_scale, DrawDeviations(config.learning.domain_randomization, {}, 1e-3, seed).mass_scale);
    for (int k = 0; k < 400; ++k) {
      const learning::StepResult& step = env.Step(middle);
      ++steps;
      ASSERT_TRUE(step.observation.allFinite()) << "seed " << seed << ", step " << k;
      ASSERT_TRUE(std::isfinite(step.reward)) << "seed " << seed << ", step " << k;
      if (step.terminated || step.truncated) break;
    }
  }
  EXPECT_EQ(env.tracking()->lifetime_steps, steps);
  const Eigen::VectorXd again = env.Reset(7);
  RandomizedAgentEnvironment other(config, cdpr::Agent::kTau, "");
  EXPECT_EQ(other.Reset(7), again);
  EXPECT_NE(other.Reset(8), again);
}

TEST(RandomizedAgentEnvironment, WithoutRangesTheTrainingEnvironmentIsTheAgents) {
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  AgentEnvironment plain = MakeTrainingEnvironment(config, cdpr::Agent::kTau, "");
  EXPECT_EQ(dynamic_cast<RandomizedAgentEnvironment*>(plain.env.get()), nullptr);
  cdpr::CdprEnvironment agent = MakeAgentEnvironment(config, cdpr::Agent::kTau, "");
  EXPECT_EQ(plain.env->Reset(3), agent.env->Reset(3));
  AgentEnvironment randomized = MakeTrainingEnvironment(RandomizedConfig(), cdpr::Agent::kTau, "");
  EXPECT_NE(dynamic_cast<RandomizedAgentEnvironment*>(randomized.env.get()), nullptr);
}

}  // namespace
}  // namespace rcdpr::experiments
