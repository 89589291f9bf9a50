#include "experiments/config/learning_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;
using learning::Td3Config;

std::string ShippedText() {
  std::ifstream file(test::ConfigPath("default.yaml"));
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The shipped configuration with its pi3 overrides replaced by `on_priors` (empty: removed).
std::string WithOnPriors(const std::string& on_priors) {
  std::string text = ShippedText();
  const std::string shipped =
      "      on_priors:\n        pose_error: {orientation_scale_rad: 0.03, angular_velocity_scale_rad_per_s: 0.15}\n";
  const auto at = text.find(shipped);
  EXPECT_NE(at, std::string::npos) << "the shipped configuration changed: update this test";
  if (at != std::string::npos) text.replace(at, shipped.size(), on_priors);
  return text;
}

TEST(LearningConfig, ResolvesTableIThenTheCommonThenTheAgentOverrides) {
  const LearningConfig config = ReadLearningConfig(systems::ConfigFile::Load(test::ConfigPath("default.yaml")));
  const Td3Config& tau = config.agents.at(Agent::kTau).td3;
  const learning::OffPolicyConfig& tau_loop = config.agents.at(Agent::kTau).loop;
  EXPECT_EQ(tau_loop.episodes, 500);                // Table I
  EXPECT_EQ(tau_loop.batch_size, 512);              // Table I
  EXPECT_EQ(tau_loop.warmup_steps, 500);            // learning.td3
  EXPECT_DOUBLE_EQ(tau.actor_learning_rate, 1e-4);  // learning.agents.tau.td3
  EXPECT_DOUBLE_EQ(tau.discount, 0.9);
  EXPECT_EQ(tau_loop.evaluation_seeds.size(), 10u);
  EXPECT_EQ(tau_loop.evaluation_seeds.front(), 1000000u);
  EXPECT_DOUBLE_EQ(config.agents.at(Agent::kEndToEnd).weights.w5, 0.5);
  EXPECT_DOUBLE_EQ(config.agents.at(Agent::kTau).weights.w4, 0.0);  // eq. (9) has three terms
}

TEST(LearningConfig, ThePoseErrorSectionAddsTheOrientation) {
  std::string text = ShippedText();
  const LearningConfig shipped = ReadLearningConfig(systems::ConfigFile::Parse(text, "shipped.yaml"));
  EXPECT_DOUBLE_EQ(shipped.pose_error.orientation_error_rad, 0.05);
  EXPECT_DOUBLE_EQ(shipped.pose_error.angular_velocity_error_rad_per_s, 0.25);
  const std::string line = "  pose_error: {orientation_scale_rad: 0.05, angular_velocity_scale_rad_per_s: 0.25}\n";
  ASSERT_NE(text.find(line), std::string::npos) << "the shipped configuration changed: update this test";
  std::string xy_only = text;
  xy_only.erase(xy_only.find(line), line.size());
  EXPECT_EQ(ReadLearningConfig(systems::ConfigFile::Parse(xy_only, "xy.yaml")).pose_error.orientation_error_rad, 0.0);
  text.replace(text.find(line), line.size(),
               "  pose_error: {orientation_scale_rad: 0.02, angular_velocity_scale_rad_per_s: 0.1}\n");
  const LearningConfig with = ReadLearningConfig(systems::ConfigFile::Parse(text, "pose.yaml"));
  EXPECT_DOUBLE_EQ(with.pose_error.orientation_error_rad, 0.02);
  EXPECT_DOUBLE_EQ(with.pose_error.angular_velocity_error_rad_per_s, 0.1);
  EXPECT_THAT(
      [&] {
        std::string bad = text;
        bad.replace(bad.find("orientation_scale_rad: 0.02"), 27, "orientation_scale_rad: 0");
        ReadLearningConfig(systems::ConfigFile::Parse(bad, "bad.yaml"));
      },
      ::testing::ThrowsMessage<systems::ConfigError>(
          ::testing::HasSubstr("field 'learning.pose_error.orientation_scale_rad'")));
}

TEST(LearningConfig, TheTensionAgentOnThePriorsTakesItsOwnOverridesOnTop) {
  const LearningConfig config = ReadLearningConfig(systems::ConfigFile::Parse(
      WithOnPriors("      on_priors:\n        td3: {actor_learning_rate: 0.0002, episodes: 2000}\n"), "pi3.yaml"));
  const AgentTrainingConfig& on_slider_policy = config.For(Agent::kTension, false);
  const AgentTrainingConfig& on_priors = config.For(Agent::kTension, true);
  EXPECT_DOUBLE_EQ(on_slider_policy.td3.actor_learning_rate, 1e-4);  // learning.agents.tension.td3
  EXPECT_EQ(on_slider_policy.loop.updates_per_step, 2);
  EXPECT_EQ(on_slider_policy.loop.episodes, 1500);            // learning.agents.tension.td3 (Table I: 1000)
  EXPECT_DOUBLE_EQ(on_priors.td3.actor_learning_rate, 2e-4);  // on_priors.td3
  EXPECT_EQ(on_priors.loop.episodes, 2000);
  EXPECT_EQ(on_priors.loop.updates_per_step, 2);  // from learning.agents.tension.td3, beneath
  EXPECT_EQ(on_priors.loop.batch_size, 2048);     // Table I, shared
  EXPECT_EQ(on_priors.loop.warmup_steps, 500);    // learning.td3, shared
  EXPECT_DOUBLE_EQ(on_priors.weights.w2, on_slider_policy.weights.w2);
  EXPECT_EQ(on_priors.loop.evaluation_seeds, on_slider_policy.loop.evaluation_seeds);
  // Other agents ignore the flag.
  EXPECT_EQ(&config.For(Agent::kSlider, true), &config.agents.at(Agent::kSlider));
}

TEST(LearningConfig, TheShippedTensionAgentsTrainAlikeButForPi3sPoseTerm) {
  const LearningConfig config = ReadLearningConfig(systems::ConfigFile::Load(test::ConfigPath("default.yaml")));
  EXPECT_EQ(config.For(Agent::kTension, true).td3.ToFields(), config.For(Agent::kTension, false).td3.ToFields());
  EXPECT_EQ(config.For(Agent::kTension, true).loop.ToFields(), config.For(Agent::kTension, false).loop.ToFields());
  EXPECT_EQ(config.For(Agent::kTension, true).loop.episodes, 1500);
  EXPECT_DOUBLE_EQ(config.For(Agent::kTension, true).pose_error.orientation_error_rad, 0.03);
  EXPECT_DOUBLE_EQ(config.For(Agent::kTension, false).pose_error.orientation_error_rad, 0.05);
}

TEST(LearningConfig, WithoutOnPriorsBothTensionSettingsAreTheSame) {
  const LearningConfig config = ReadLearningConfig(systems::ConfigFile::Parse(WithOnPriors(""), "no_on_priors.yaml"));
  EXPECT_EQ(config.For(Agent::kTension, true).td3.ToFields(), config.For(Agent::kTension, false).td3.ToFields());
  EXPECT_EQ(config.For(Agent::kTension, true).loop.ToFields(), config.For(Agent::kTension, false).loop.ToFields());
}

TEST(LearningConfig, AnAgentOrPi3sSettingMayHaveAPoseTermOfItsOwn) {
  const LearningConfig shipped = ReadLearningConfig(systems::ConfigFile::Parse(ShippedText(), "shipped.yaml"));
  for (Agent agent : {Agent::kTau, Agent::kEndToEnd, Agent::kSlider, Agent::kTension}) {
    EXPECT_DOUBLE_EQ(shipped.For(agent, false).pose_error.orientation_error_rad, 0.05) << AgentName(agent);
  }
  // pi3's tension agent has its own, tighter one.
  EXPECT_DOUBLE_EQ(shipped.For(Agent::kTension, true).pose_error.orientation_error_rad, 0.03);
  EXPECT_DOUBLE_EQ(shipped.For(Agent::kTension, true).pose_error.angular_velocity_error_rad_per_s, 0.15);
  const LearningConfig tighter = ReadLearningConfig(
      systems::ConfigFile::Parse(WithOnPriors("      on_priors:\n        pose_error: {orientation_scale_rad: 0.02, "
                                              "angular_velocity_scale_rad_per_s: 0.1}\n"),
                                 "pi3.yaml"));
  EXPECT_DOUBLE_EQ(tighter.For(Agent::kTension, true).pose_error.orientation_error_rad, 0.02);
  EXPECT_DOUBLE_EQ(tighter.For(Agent::kTension, true).pose_error.angular_velocity_error_rad_per_s, 0.1);
  EXPECT_DOUBLE_EQ(tighter.For(Agent::kTension, false).pose_error.orientation_error_rad, 0.05);  // pi4's
  // Without its own td3, pi3's setting keeps the tension agent's.
  EXPECT_EQ(tighter.For(Agent::kTension, true).td3.ToFields(), tighter.For(Agent::kTension, false).td3.ToFields());
  std::string own = ShippedText();
  const std::string tau_reward = "      reward: {w1: 1.0, w2: 0.2, w3: 0.5}\n";
  own.insert(own.find(tau_reward) + tau_reward.size(),
             "      pose_error: {orientation_scale_rad: 0.1, angular_velocity_scale_rad_per_s: 0.5}\n");
  const LearningConfig tau_own = ReadLearningConfig(systems::ConfigFile::Parse(own, "tau.yaml"));
  EXPECT_DOUBLE_EQ(tau_own.For(Agent::kTau, false).pose_error.orientation_error_rad, 0.1);
  EXPECT_DOUBLE_EQ(tau_own.For(Agent::kEndToEnd, false).pose_error.orientation_error_rad, 0.05);
  own.replace(own.find("orientation_scale_rad: 0.1"), 26, "orientation_scale_rad: -1");
  EXPECT_THAT([&] { ReadLearningConfig(systems::ConfigFile::Parse(own, "bad.yaml")); },
              ::testing::ThrowsMessage<systems::ConfigError>(
                  ::testing::HasSubstr("field 'learning.agents.tau.pose_error.orientation_scale_rad'")));
}

TEST(LearningConfig, ErrorsInOnPriorsNameTheField) {
  const auto error_of = [](const std::string& on_priors) -> std::string {
    try {
      ReadLearningConfig(systems::ConfigFile::Parse(WithOnPriors(on_priors), "bad.yaml"));
    } catch (const systems::ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error_of("      on_priors:\n        td3: {actor_rate: 0.1}\n"),
              testing::HasSubstr("field 'learning.agents.tension.on_priors.td3.actor_rate'"));
  EXPECT_THAT(error_of("      on_priors:\n        td3: {batch_size: 0}\n"),
              testing::AllOf(testing::HasSubstr("field 'learning.agents.tension.on_priors.td3.batch_size'"),
                             testing::HasSubstr("batch_size is invalid (expected an integer in [1, 65536], got 0)")));
  // The field that made the settings invalid, not the first of its mapping.
  EXPECT_THAT(error_of("      on_priors:\n        td3: {discount: 0.9, tau: 2.0}\n"),
              testing::HasSubstr("field 'learning.agents.tension.on_priors.td3.tau'"));
  EXPECT_THAT(error_of("      on_priors:\n        td3: {discount: 0.9, batch_size: many}\n"),
              testing::HasSubstr("field 'learning.agents.tension.on_priors.td3.batch_size'"));
  EXPECT_THAT(error_of("      on_priors:\n        reward: {w1: 1.0}\n        td3: {}\n"),
              testing::HasSubstr("learning.agents.tension.on_priors.reward"));
}

std::string ErrorOf(const std::string& text) {
  try {
    ReadLearningConfig(systems::ConfigFile::Parse(text, "bad.yaml"));
  } catch (const systems::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string Edited(const std::string& from, const std::string& to) {
  std::string text = ShippedText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(LearningConfig, IntegerFieldsAreRangeChecked) {
  EXPECT_THAT(
      ErrorOf(Edited("evaluation_trajectories: 10", "evaluation_trajectories: 1e3")),
      testing::HasSubstr("field 'learning.evaluation_trajectories': expected an integer in [1, 1000], got '1e3'"));
  EXPECT_THAT(ErrorOf(Edited("evaluation_trajectories: 10", "evaluation_trajectories: 4294967297")),
              testing::HasSubstr("expected an integer in [1, 1000], got '4294967297'"));
  EXPECT_THAT(
      ErrorOf(Edited("first_evaluation_seed: 1000000", "first_evaluation_seed: -0")),
      testing::HasSubstr("field 'learning.first_evaluation_seed': expected an integer in [0, 2147483647], got '-0'"));
  EXPECT_THAT(
      ErrorOf(Edited("checkpoint_every_episodes: 50", "checkpoint_every_episodes: 3.5")),
      testing::HasSubstr("field 'learning.checkpoint_every_episodes': expected an integer in [1, 1000000], got '3.5'"));
  EXPECT_THAT(ErrorOf(Edited("warmup_steps: 500", "warmup_steps: 1e3")),
              testing::HasSubstr("field 'learning.td3.warmup_steps'"));
  EXPECT_THAT(ErrorOf(Edited("td3: {actor_learning_rate: 0.0001, discount: 0.9, updates_per_step: 2}",
                             "td3: {actor_learning_rate: 0.0001, discount: 0.9, updates_per_step: 4294967298}")),
              testing::AllOf(testing::HasSubstr("field 'learning.agents.tau.td3.updates_per_step'"),
                             testing::HasSubstr("expected a 32-bit integer, got '4294967298'")));
}

TEST(LearningConfig, DuplicateTd3OverridesNameBothLines) {
  const std::string from = "td3: {actor_learning_rate: 0.0001, discount: 0.9, updates_per_step: 2}";
  const std::string text = Edited(from, "td3: {actor_learning_rate: 0.0001, discount: 0.9, discount: 0.5}");
  const std::string line =
      std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("discount: 0.5")), '\n'));
  EXPECT_THAT(ErrorOf(text), testing::HasSubstr("bad.yaml:" + line +
                                                ": duplicate field 'learning.agents.tau.td3.discount' "
                                                "(first at line " +
                                                line + ", again at line " + line + ")"));
}

// learning.fine_tuning.td3 is the last layer over every agent's settings, for runs from a given
// actor only; the agent's own settings beneath it stay.
TEST(LearningConfig, FineTuningSettingsLayerOverEveryAgent) {
  const LearningConfig config = ReadLearningConfig(systems::ConfigFile::Load(test::ConfigPath("default.yaml")));
  for (Agent agent : {Agent::kTau, Agent::kEndToEnd, Agent::kSlider, Agent::kTension}) {
    const AgentTrainingConfig& training = config.agents.at(agent);
    EXPECT_EQ(training.fine_tuning_loop.warmup_steps, 0) << AgentName(agent);
    EXPECT_GT(training.fine_tuning_loop.actor_start_steps, 0) << AgentName(agent);
    EXPECT_EQ(training.loop.actor_start_steps, 0) << AgentName(agent);
    EXPECT_EQ(training.fine_tuning_loop.batch_size, training.loop.batch_size) << AgentName(agent);
    EXPECT_EQ(training.fine_tuning_loop.evaluation_seeds, training.loop.evaluation_seeds) << AgentName(agent);
    EXPECT_LT(training.fine_tuning_td3.exploration_noise, training.td3.exploration_noise) << AgentName(agent);
    EXPECT_DOUBLE_EQ(training.fine_tuning_td3.discount, training.td3.discount) << AgentName(agent);
  }
  EXPECT_EQ(config.For(Agent::kTension, true).fine_tuning_loop.updates_per_step, 2);

  std::string text = ShippedText();
  const auto at = text.find("  fine_tuning:\n    td3: {");
  ASSERT_NE(at, std::string::npos) << "the shipped configuration changed: update this test";
  std::string unknown = text;
  unknown.replace(at, 15, "  fine_tuning:\n    rate: 1\n");
  EXPECT_THAT([&] { ReadLearningConfig(systems::ConfigFile::Parse(unknown, "unknown.yaml")); },
              ::testing::ThrowsMessage<systems::ConfigError>(::testing::HasSubstr("learning.fine_tuning.rate")));
  std::string invalid = text;
  invalid.replace(invalid.find("actor_start_steps: "), 19, "actor_start_steps: -");
  EXPECT_THAT([&] { ReadLearningConfig(systems::ConfigFile::Parse(invalid, "invalid.yaml")); },
              ::testing::ThrowsMessage<systems::ConfigError>(::testing::HasSubstr("actor_start_steps")));
}

}  // namespace
}  // namespace rcdpr::experiments
