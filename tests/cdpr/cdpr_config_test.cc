#include "cdpr/config/cdpr_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;

std::string DefaultText() {
  std::ifstream file(test::ConfigPath("default.yaml"));
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The default file with the first occurrence of `from` replaced by `to`.
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = DefaultText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::string ErrorOf(const std::string& text) {
  try {
    const systems::ConfigFile file = systems::ConfigFile::Parse(text, "robot.yaml");
    ReadCdprConfig(file);
    for (const char* other : {"prior", "learning"}) {
      if (file.HasSection(other)) file.Section(other);  // other modules' sections
    }
    file.RejectUnreadSections();
  } catch (const systems::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError";
  return {};
}

TEST(CdprConfig, ReadsTheShippedFiles) {
  const CdprConfig config = test::DefaultConfig();
  EXPECT_EQ(config.robot.mass_kg, 0.1);
  EXPECT_NEAR(config.robot.cables[1].rail_angle_rad, 1.5707963267948966, 1e-15);
  EXPECT_EQ(config.robot.cables[0].attachment_m, Eigen::Vector2d(-0.08, 0.02));
  EXPECT_EQ(config.simulation.integrator.type, systems::IntegratorType::kRungeKutta4);
  EXPECT_EQ(config.simulation.integrator.fixed_step_s, 1e-3);
  EXPECT_EQ(config.noise.sigmas[4], 5e-3);
  EXPECT_EQ(config.trajectory.num_waypoints, 4);
  const CdprConfig authors = LoadCdprConfig(test::ConfigPath("authors.yaml"));
  EXPECT_EQ(authors.robot.cables[0].attachment_m, Eigen::Vector2d(-0.08, -0.02));
}

TEST(CdprConfig, RejectsNonPositiveMassAtItsLine) {
  const std::string text = Edited("mass_kg: 0.1", "mass_kg: -0.1");
  EXPECT_THAT(ErrorOf(text), HasSubstr("robot.yaml:" + std::to_string(LineOf(text, "mass_kg")) +
                                       ": field 'robot.mass_kg': expected a mass > 0 kg, got '-0.1'"));
}

TEST(CdprConfig, RejectsNonPositiveInertia) {
  EXPECT_THAT(ErrorOf(Edited("inertia_kg_m2: 2.2666666666666667e-4", "inertia_kg_m2: 0")),
              HasSubstr("field 'robot.inertia_kg_m2': expected an inertia > 0 kg m^2, got '0'"));
}

TEST(CdprConfig, RejectsCrossedTensionLimits) {
  EXPECT_THAT(ErrorOf(Edited("tension_max_n: 2.0", "tension_max_n: 0.5")),
              HasSubstr("field 'robot.tension_max_n': expected a maximum tension above tension_min_n, got '0.5'"));
}

TEST(CdprConfig, RejectsAnEmptySliderRange) {
  EXPECT_THAT(ErrorOf(Edited("slider_travel_m: [0.0, 0.57]", "slider_travel_m: [0.3, 0.2]")),
              HasSubstr("field 'robot.slider_travel_m': expected a travel [min, max] with min <= max"));
}

TEST(CdprConfig, RejectsCoincidentAnchors) {
  const std::string text =
      Edited("rail_origin_m: [0.86, 0.145], rail_angle_deg: 90.0", "rail_origin_m: [0.145, 0.0], rail_angle_deg: 0.0");
  EXPECT_THAT(ErrorOf(text), HasSubstr("field 'robot.cables': expected anchors that never coincide, but the rails of "
                                       "cables 0 and 1 meet"));
}

// The geometry against the frame: each of these was accepted, and the prior then came out worse
// than the fixed sliders (kappa 0.16 against 0.83 with a 5 m travel), or the trajectory search
// failed with a message about kappa_margin and an internal seed.
TEST(CdprConfig, RejectsRailsThatLeaveTheFrame) {
  EXPECT_THAT(ErrorOf(Edited("slider_travel_m: [0.0, 0.57]", "slider_travel_m: [0.0, 5.0]")),
              HasSubstr("field 'robot.cables': expected rails on the frame [0, 0.86]^2 (at most 0.043 m outside "
                        "it) over the slider travel, but cable 0's anchor is at (5.145, 0) m at travel 5 m"));
  EXPECT_THAT(ErrorOf(Edited("rail_origin_m: [0.145, 0.0]", "rail_origin_m: [5.0, 5.0]")),
              HasSubstr("but cable 0's anchor is at (5, 5) m at travel 0 m"));
  EXPECT_THAT(ErrorOf(Edited("rail_origin_m: [0.145, 0.0]", "rail_origin_m: [0.145, -0.05]")),
              HasSubstr("cable 0's anchor is at (0.145, -0.05) m"));
  // A rail mounted a few millimetres off the frame's edge is a robot, as the robustness study's are.
  EXPECT_NO_THROW(ReadCdprConfig(
      systems::ConfigFile::Parse(Edited("rail_origin_m: [0.145, 0.0]", "rail_origin_m: [0.145, -0.01]"), "r.yaml")));
}

TEST(CdprConfig, RejectsAPlatformOrFrameOutOfProportion) {
  EXPECT_THAT(ErrorOf(Edited("platform_width_m: 0.16", "platform_width_m: 0.9")),
              HasSubstr("field 'robot.platform_width_m': expected a platform that fits in the frame (diagonal "
                        "0.900888 m, frame side 0.86 m)"));
  EXPECT_THAT(ErrorOf(Edited("frame_side_m: 0.86", "frame_side_m: 1e300")),
              HasSubstr("field 'robot.frame_side_m': expected a frame side in (0, 1000] m, got '1e300'"));
}

// A tiny inertia made RK4 fail at the first step with an integrator error naming no field.
TEST(CdprConfig, RejectsAnInertiaTooSmallForTheFixedStep) {
  EXPECT_THAT(ErrorOf(Edited("inertia_kg_m2: 2.2666666666666667e-4", "inertia_kg_m2: 1e-9")),
              HasSubstr("field 'robot.inertia_kg_m2': expected an inertia of at least 4e-06 kg m^2 (its damping makes "
                        "a mode of 1e+07 1/s, which rk4 at 0.001 s follows only below 2780 1/s), or "
                        "simulation.integrator cvode-bdf, got '1e-9'"));
  const std::string bdf = Edited("integrator: rk4", "integrator: cvode-bdf");
  EXPECT_NO_THROW(
      ReadCdprConfig(systems::ConfigFile::Parse(bdf.substr(0, bdf.find("inertia_kg_m2")) + "inertia_kg_m2: 1e-9" +
                                                    bdf.substr(bdf.find('\n', bdf.find("inertia_kg_m2"))),
                                                "r.yaml")));
}

TEST(CdprConfig, RejectsAControlPeriodThatIsNoMultipleOfTheDynamicsPeriod) {
  EXPECT_THAT(ErrorOf(Edited("control_period_s: 0.05", "control_period_s: 0.0505")),
              HasSubstr("field 'simulation.control_period_s': expected a whole multiple of dynamics_period_s"));
}

TEST(CdprConfig, RejectsAKappaMarginWhereThePlatformCannotBeHeld) {
  EXPECT_THAT(ErrorOf(Edited("kappa_margin: 0.3", "kappa_margin: 0.1")),
              HasSubstr("field 'trajectory.kappa_margin': expected a margin in [tension_min_n / tension_max_n, 1)"));
}

TEST(CdprConfig, RejectsMissingUnknownAndMistypedFields) {
  EXPECT_THAT(ErrorOf(Edited("  mass_kg: 0.1\n", "")), HasSubstr("missing field 'robot.mass_kg' (a number)"));
  const std::string unknown = Edited("  mass_kg: 0.1\n", "  mass_kg: 0.1\n  mass_lb: 0.2\n");
  EXPECT_THAT(ErrorOf(unknown), HasSubstr("robot.yaml:" + std::to_string(LineOf(unknown, "mass_lb")) +
                                          ": unknown field 'robot.mass_lb'"));
  EXPECT_THAT(ErrorOf(Edited("waypoints: 4", "waypoints: four")),
              HasSubstr("field 'trajectory.waypoints': expected an integer in [2, 100], got 'four'"));
  EXPECT_THAT(ErrorOf(Edited("slider_travel_m: [0.0, 0.57]", "slider_travel_m: [0.0]")),
              HasSubstr("field 'robot.slider_travel_m': expected a list of 2 finite numbers, got 1 entries"));
  EXPECT_THAT(ErrorOf(Edited("integrator: rk4", "integrator: euler")),
              HasSubstr("field 'simulation.integrator': expected one of rk4, cvode-bdf, cvode-adams, got 'euler'"));
  EXPECT_THAT(ErrorOf(Edited("attachment_m: [-0.08, 0.02]}", "attachment_m: [-0.08, 0.02], colour: red}")),
              HasSubstr("unknown field 'robot.cables[0].colour'"));
}

TEST(CdprConfig, RejectsDuplicateFieldsAndSections) {
  const std::string field = Edited("  mass_kg: 0.1\n", "  mass_kg: 0.1\n  mass_kg: 5.0\n");
  const int line = LineOf(field, "mass_kg");
  EXPECT_THAT(ErrorOf(field), HasSubstr("robot.yaml:" + std::to_string(line + 1) +
                                        ": duplicate field 'robot.mass_kg' "
                                        "(first at line " +
                                        std::to_string(line) + ", again at line " + std::to_string(line + 1) + ")"));
  const std::string text = DefaultText();
  const std::string section = text + "robot:\n  mass_kg: 5.0\n";
  EXPECT_THAT(ErrorOf(section),
              HasSubstr("duplicate section 'robot' (first at line " + std::to_string(LineOf(text, "robot:")) +
                        ", again at line " +
                        std::to_string(1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'))) + ")"));
}

// Integer fields: a clear error instead of a wrapped or truncated value.
TEST(CdprConfig, IntegerFieldsAreRangeChecked) {
  for (const char* value : {"4294967297", "2147483649", "1e3", "3.5", "-0", "100000", "1"}) {
    EXPECT_THAT(
        ErrorOf(Edited("waypoints: 4", std::string("waypoints: ") + value)),
        HasSubstr("field 'trajectory.waypoints': expected an integer in [2, 100], got '" + std::string(value) + "'"));
  }
  EXPECT_THAT(ErrorOf(Edited("max_attempts: 1000", "max_attempts: 4294968296")),
              HasSubstr("field 'trajectory.max_attempts': expected an integer in [1, 10000], got '4294968296'"));
  EXPECT_THAT(ErrorOf(Edited("max_attempts: 1000", "max_attempts: 0")),
              HasSubstr("field 'trajectory.max_attempts': expected an integer in [1, 10000], got '0'"));
}

// The trajectory fields are bounded before anything is drawn (see cdpr_config.cc for the reasons).
TEST(CdprConfig, TrajectoryFieldsHaveLimits) {
  EXPECT_THAT(ErrorOf(Edited("peak_speed_m_per_s: 0.1", "peak_speed_m_per_s: 100")),
              HasSubstr("field 'trajectory.peak_speed_m_per_s': expected a speed in [0.001, 1] m/s, got '100'"));
  EXPECT_THAT(ErrorOf(Edited("peak_speed_m_per_s: 0.1", "peak_speed_m_per_s: 0.0001")),
              HasSubstr("field 'trajectory.peak_speed_m_per_s': expected a speed in [0.001, 1] m/s, got '0.0001'"));
  for (const char* spacing : {"[0.0001, 0.15]", "[0.08, 2.0]", "[0.15, 0.08]", "[0.0, 0.1]"}) {
    EXPECT_THAT(ErrorOf(Edited("waypoint_spacing_m: [0.08, 0.15]", std::string("waypoint_spacing_m: ") + spacing)),
                HasSubstr("field 'trajectory.waypoint_spacing_m': expected [min, max] with 0.001 <= min <= max <= "
                          "robot.frame_side_m (m)"))
        << spacing;
  }
  // The longest reference these could draw: 5 * 99 * 0.5 / 0.01 = 24750 s.
  const std::string long_text = Edited("waypoints: 4\n  waypoint_spacing_m: [0.08, 0.15]\n  peak_speed_m_per_s: 0.1",
                                       "waypoints: 100\n  waypoint_spacing_m: [0.08, 0.5]\n  peak_speed_m_per_s: 0.01");
  EXPECT_THAT(ErrorOf(long_text),
              HasSubstr("field 'trajectory.peak_speed_m_per_s': expected a speed at which no reference lasts more than "
                        "600 s, but 5 * (waypoints - 1) * waypoint_spacing_m[1] / peak_speed_m_per_s = 24750 s"));
  // The shortest: 1 * 0.02 / 1 = 0.02 s, less than the control period of 0.05 s.
  const std::string short_text = Edited("waypoints: 4\n  waypoint_spacing_m: [0.08, 0.15]\n  peak_speed_m_per_s: 0.1",
                                        "waypoints: 2\n  waypoint_spacing_m: [0.02, 0.15]\n  peak_speed_m_per_s: 1.0");
  EXPECT_THAT(ErrorOf(short_text),
              HasSubstr("field 'trajectory.peak_speed_m_per_s': expected a speed at which every reference lasts one "
                        "control and one log period (0.05 s), but (waypoints - 1) * waypoint_spacing_m[0] / "
                        "peak_speed_m_per_s = 0.02 s"));
}

TEST(CdprConfig, SimulationPeriodsHaveLimits) {
  EXPECT_THAT(ErrorOf(Edited("dynamics_period_s: 0.001", "dynamics_period_s: 1.0e-9")),
              HasSubstr("field 'simulation.dynamics_period_s': expected a period in [1e-05, 0.01] s, got '1.0e-9'"));
  EXPECT_THAT(ErrorOf(Edited("control_period_s: 0.05", "control_period_s: 10.0")),
              HasSubstr("field 'simulation.control_period_s': expected a period in [0.001, 1] s, got '10.0'"));
  EXPECT_THAT(ErrorOf(Edited("log_period_s: 0.01", "log_period_s: 0.0001")),
              HasSubstr("field 'simulation.log_period_s': expected a period in [0.001, 1] s, got '0.0001'"));
}

TEST(CdprConfig, RejectsUnknownSectionsAndUnreadableFiles) {
  EXPECT_THAT(ErrorOf(DefaultText() + "\nextras:\n  a: 1\n"), HasSubstr("unknown section(s): 'extras' (line"));
  EXPECT_THAT(ErrorOf("robot: [1, 2"), HasSubstr("robot.yaml:1: invalid YAML"));
  try {
    LoadCdprConfig("/nonexistent/robot.yaml");
    ADD_FAILURE() << "no error";
  } catch (const systems::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.yaml: cannot open the configuration file"));
  }
}

}  // namespace
}  // namespace rcdpr::cdpr
