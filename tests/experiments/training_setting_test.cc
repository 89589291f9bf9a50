#include "experiments/training/training_setting.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/io/csv_file.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string ShippedPolicy(const std::string& name) { return test::ShippedPolicies() + "/seed-0/" + name; }

TEST(TrainingSetting, NamesEveryFieldThatDiffers) {
  ExperimentConfig heavier = test::ShippedExperimentConfig();
  heavier.cdpr.robot.mass_kg = 0.2;
  heavier.cdpr.robot.cables[2].attachment_m.x() = 0.05;
  EXPECT_EQ(DescribeSettingDifferences(DeploymentFields(test::ShippedExperimentConfig()), DeploymentFields(heavier)),
            "robot.cables[2].attachment_m: trained with 0.08 -0.02, this configuration has 0.05 -0.02; "
            "robot.mass_kg: trained with 0.1, this configuration has 0.2");
  EXPECT_EQ(DescribeSettingDifferences(DeploymentFields(heavier), DeploymentFields(heavier)), "");
  SettingFields fewer = DeploymentFields(heavier);
  fewer.pop_back();
  EXPECT_THAT(DescribeSettingDifferences(fewer, DeploymentFields(heavier)),
              HasSubstr("simulation.control_period_s: not recorded, this configuration has 0.05"));
}

TEST(TrainingSetting, TrainingFieldsAddWhatChangesWhatIsLearned) {
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const SettingFields on_priors = TrainingFields(config, Agent::kTension, "");
  const SettingFields on_slider = TrainingFields(config, Agent::kTension, "out/slider/best.policy");
  // pi3's setting has a pose term of its own (learning.agents.tension.on_priors.pose_error).
  EXPECT_EQ(DescribeSettingDifferences(on_priors, on_slider),
            "slider_block: trained with priors, this configuration has slider policy out/slider/best.policy; "
            "learning.pose_error.orientation_scale_rad: trained with 0.03, this configuration has 0.05; "
            "learning.pose_error.angular_velocity_scale_rad_per_s: trained with 0.15, this configuration has 0.25");
  ExperimentConfig other = config;
  other.cdpr.noise.sigmas[0] = 2e-3;
  other.learning.agents[Agent::kTau].weights.w2 = 0.5;
  EXPECT_EQ(DescribeSettingDifferences(TrainingFields(config, Agent::kTau, ""), TrainingFields(other, Agent::kTau, "")),
            "noise.sigmas: trained with 0.001 0.001 0.001 0.005 0.005 0.005, this configuration has 0.002 0.001 "
            "0.001 0.005 0.005 0.005; learning.weights.w2: trained with " +
                systems::FormatShortest(config.learning.agents.at(Agent::kTau).weights.w2) +
                ", this configuration has 0.5");
  EXPECT_EQ(ParseSettingFields(FormatSettingFields(on_slider)), on_slider);
  EXPECT_THAT([] { ParseSettingFields("robot.mass_kg 0.1\n"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("a malformed training-setting line 'robot.mass_kg 0.1'")));
}

TEST(TrainingSetting, AShippedActorFitsOnlyItsAgentAndRobot) {
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const learning::ActorPolicy slider = learning::ActorPolicy::Load(ShippedPolicy("slider.policy"));
  EXPECT_NO_THROW(CheckActorFits(slider, "slider.policy", Agent::kSlider, config));
  // slider.policy saved as tau.policy: same sizes, another agent.
  EXPECT_THAT([&] { CheckActorFits(slider, "tau.policy", Agent::kTau, config); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("tau.policy: holds an actor of agent slider, where an actor of agent tau is needed")));
  ExperimentConfig heavier = config;
  heavier.cdpr.robot.mass_kg = 0.2;
  EXPECT_THAT([&] { CheckActorFits(slider, "slider.policy", Agent::kSlider, heavier); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("slider.policy: trained on another robot or control period than this configuration's "
                            "(robot.mass_kg: trained with 0.1, this configuration has 0.2)")));
  learning::CheckpointMetadata old_metadata = slider.metadata();
  old_metadata.strings.erase(kTrainedWithKey);
  const learning::ActorPolicy old(slider.actor(), slider.action_bounds(), old_metadata);
  EXPECT_THAT([&] { CheckActorFits(old, "old.policy", Agent::kSlider, config); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  "old.policy: written before policy files recorded the robot they were trained with; convert it once "
                  "with: rcdpr convert-policy --policy old.policy")));
}

}  // namespace
}  // namespace rcdpr::experiments
