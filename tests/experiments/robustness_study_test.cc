#include "experiments/robustness/robustness_study.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "systems/config/config_file.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string ShippedStudy() { return std::string(RCDPR_SOURCE_DIR) + "/examples/config/studies/robustness.yaml"; }

// `text` as a study file in the temporary directory.
std::string WriteStudyFile(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string path = (std::filesystem::temp_directory_path() /
                      ("rcdpr_study_" + std::to_string(::getpid()) + "_" + info->name() + ".yaml"))
                         .string();
  std::ofstream(path) << text;
  return path;
}

RobustnessStudy ReadStudyText(const std::string& text) {
  return ReadRobustnessStudy(WriteStudyFile(text), test::ShippedExperimentConfig());
}

TEST(RobustnessStudy, ReadsTheShippedStudy) {
  const RobustnessStudy study = ReadRobustnessStudy(ShippedStudy(), test::ShippedExperimentConfig());
  ASSERT_GE(study.axes.size(), 5u);
  EXPECT_EQ(study.axes.front().name, "mass_scale");
  EXPECT_EQ(study.axes.front().levels, (std::vector<double>{0.7, 0.85, 1.0, 1.15, 1.3}));
  const auto stiffness = std::find_if(study.axes.begin(), study.axes.end(),
                                      [](const RobustnessAxis& a) { return a.field == "cable_axial_stiffness_n"; });
  ASSERT_NE(stiffness, study.axes.end());
  EXPECT_EQ(stiffness->levels.front(), 0.0);  // rigid first, in the study's order
  EXPECT_EQ(stiffness->base.cables.winch_mass_kg, 0.05);
  const RobustnessAxis& realistic = study.axes.back();
  EXPECT_TRUE(realistic.IsScenario());
  EXPECT_EQ(realistic.name, "realistic");
  EXPECT_EQ(realistic.levels, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(realistic.base.mass_scale, 1.15);
  EXPECT_EQ(realistic.base.rail_offsets_m[0], Eigen::Vector2d(0.003, -0.002));
}

TEST(RobustnessStudy, AFieldAxisSetsItsFieldOnItsBase) {
  const RobustnessStudy study = ReadStudyText(
      "robustness:\n  axes:\n    - field: actuator_time_constant_s\n      levels: [0.0, 0.02]\n"
      "      true_robot: {mass_scale: 1.2}\n");
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const ExperimentConfig at = ConfigAtLevel(config, study.axes[0], 1, 7);
  EXPECT_EQ(at.cdpr.true_robot.actuator_time_constant_s, 0.02);
  EXPECT_EQ(at.cdpr.true_robot.mass_scale, 1.2);
  EXPECT_EQ(ConfigAtLevel(config, study.axes[0], 0, 7).cdpr.true_robot.actuator_time_constant_s, 0.0);
  // Nothing but the true robot changes.
  EXPECT_EQ(at.cdpr.robot.mass_kg, config.cdpr.robot.mass_kg);
  EXPECT_EQ(at.cdpr.simulation.dynamics_period_s, config.cdpr.simulation.dynamics_period_s);
}

TEST(RobustnessStudy, AScenarioIsTheConfigurationsRobotAndThenItself) {
  const RobustnessStudy study = ReadStudyText(
      "robustness:\n  scenarios:\n    - name: heavy\n      true_robot: {mass_scale: 1.3, inertia_scale: 1.1}\n");
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  EXPECT_TRUE(ConfigAtLevel(config, study.axes[0], 0, 1).cdpr.true_robot.IsNominal());
  const cdpr::RobotDeviations heavy = ConfigAtLevel(config, study.axes[0], 1, 1).cdpr.true_robot;
  EXPECT_EQ(heavy.mass_scale, 1.3);
  EXPECT_EQ(heavy.inertia_scale, 1.1);
}

// Each cable's offset has exactly the level's length, in a direction that depends on the reference
// and the axis only; over many references the directions are uniform in angle.
TEST(RobustnessStudy, OffsetsHaveTheLevelsLengthInDrawnDirections) {
  const RobustnessStudy study =
      ReadStudyText("robustness:\n  axes:\n    - field: rail_offset_m\n      levels: [0.0, 0.004]\n");
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const ExperimentConfig at = ConfigAtLevel(config, study.axes[0], 1, 11);
  for (int i = 0; i < cdpr::kNumCables; ++i) {
    EXPECT_NEAR(at.cdpr.true_robot.rail_offsets_m[i].norm(), 0.004, 1e-15);
    EXPECT_TRUE(at.cdpr.true_robot.attachment_offsets_m[i].isZero(0.0));
  }
  EXPECT_EQ(ConfigAtLevel(config, study.axes[0], 1, 11).cdpr.true_robot.rail_offsets_m[2],
            at.cdpr.true_robot.rail_offsets_m[2]);
  EXPECT_NE(ConfigAtLevel(config, study.axes[0], 1, 12).cdpr.true_robot.rail_offsets_m[2],
            at.cdpr.true_robot.rail_offsets_m[2]);
  EXPECT_NE(OffsetDirections(11, "rail_offset_m")[0], OffsetDirections(11, "attachment_offset_m")[0]);
  // Uniform angles: the mean of cos and sin vanishes (SD of each mean: sqrt(1/2 / 8000) = 0.008),
  // and each quadrant holds a quarter of the draws.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::array<int, 4> quadrants{};
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    for (const Eigen::Vector2d& d : OffsetDirections(seed, "rail_offset_m")) {
      EXPECT_NEAR(d.norm(), 1.0, 1e-15);
      sum += d;
      ++quadrants[(d.x() < 0) * 2 + (d.y() < 0)];
    }
  }
  EXPECT_LT((sum / 8000.0).cwiseAbs().maxCoeff(), 0.035);
  for (int count : quadrants) EXPECT_NEAR(count, 2000, 150);
}

TEST(RobustnessStudy, BadStudiesAreNamedByFieldAndLevel) {
  const auto fails = [](const std::string& text, const std::string& message) {
    EXPECT_THAT([&] { ReadStudyText(text); }, ThrowsMessage<systems::ConfigError>(HasSubstr(message))) << text;
  };
  fails("robustness:\n  axes:\n    - {field: colour, levels: [1]}\n",
        "field 'robustness.axes[0].field': expected a field of true_robot (rail_offset_m, attachment_offset_m, "
        "mass_scale");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: [1, 1.2, 1]}\n",
        "'robustness.axes[0].levels': expected a non-empty list of distinct levels");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: []}\n", "a non-empty list of distinct levels");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: [1, 0]}\n",
        "expected levels that give a valid true robot, but at 0: true_robot.mass_scale: a scale in (0, 100]");
  fails("robustness:\n  axes:\n    - {field: actuator_delay_s, levels: [0.0015]}\n",
        "but at 0.0015: true_robot.actuator_delay_s");
  fails(
      "robustness:\n  axes:\n    - {field: cable_axial_stiffness_n, levels: [2.0e5], true_robot: {winch_mass_kg: "
      "0.01}}\n",
      "but at 2e+05: elastic cables whose fastest mode is at");
  fails("robustness:\n  axes:\n    - {field: cable_axial_stiffness_n, levels: [2.0e3]}\n",
        "true_robot.winch_mass_kg: a winch mass > 0 kg");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: [1], true_robot: {mass_scale: 2}}\n",
        "'robustness.axes[0].true_robot': expected the robot the axis varies mass_scale of, without mass_scale itself");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: [1]}\n    - {field: mass_scale, levels: [2]}\n",
        "'robustness.axes[1].field': expected a name no other axis or scenario of the study has");
  fails(
      "robustness:\n  scenarios:\n    - {name: mass_scale, true_robot: {}}\n  axes:\n    - {field: mass_scale, "
      "levels: [1]}\n",
      "'robustness.scenarios[0].name': expected a name no other axis or scenario of the study has");
  fails("robustness:\n  scenarios:\n    - {name: a b, true_robot: {}}\n", "a name without spaces or commas");
  fails("robustness:\n  scenarios:\n    - {name: ab}\n",
        "'robustness.scenarios[0].true_robot': expected the scenario's");
  fails("robustness:\n  levels: [1]\n", "'robustness.axes': expected a list of axes, or a list of scenarios");
  fails("robustness:\n  axes:\n    - {field: mass_scale, levels: [1], colour: red}\n", "colour");
  fails("other: {}\n", "robustness");
}

}  // namespace
}  // namespace rcdpr::experiments
