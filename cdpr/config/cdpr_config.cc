#include "cdpr/config/cdpr_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "systems/math/constants.h"

namespace rcdpr::cdpr {
namespace {

Eigen::Vector2d ReadPoint(const systems::ConfigNode& node, const std::string& key) {
  const auto values = node.GetDoubles(key, 2);
  return {values[0], values[1]};
}

double ReadPositive(const systems::ConfigNode& node, const std::string& key, const std::string& unit) {
  const double value = node.GetDouble(key);
  if (!(value > 0.0)) node.Fail(key, "a value > 0 " + unit);
  return value;
}

double ReadNonNegative(const systems::ConfigNode& node, const std::string& key, const std::string& unit) {
  const double value = node.GetDouble(key);
  if (!(value >= 0.0)) node.Fail(key, "a value >= 0 " + unit);
  return value;
}

CdprParameters ReadRobot(const systems::ConfigNode& node) {
  CdprParameters p;
  p.frame_side_m = node.GetDouble("frame_side_m");
  const auto travel = node.GetDoubles("slider_travel_m", 2);
  p.slider_min_m = travel[0];
  p.slider_max_m = travel[1];
  const auto cables = node.GetMaps("cables");
  if (cables.size() != kNumCables) node.Fail("cables", "a list of 4 cables");
  for (int i = 0; i < kNumCables; ++i) {
    p.cables[i].rail_origin_m = ReadPoint(cables[i], "rail_origin_m");
    p.cables[i].rail_angle_rad = cables[i].GetDouble("rail_angle_deg") * systems::kPi / 180.0;
    p.cables[i].attachment_m = ReadPoint(cables[i], "attachment_m");
    cables[i].RejectUnreadFields();
  }
  p.platform_width_m = node.GetDouble("platform_width_m");
  p.platform_height_m = node.GetDouble("platform_height_m");
  p.mass_kg = node.GetDouble("mass_kg");
  p.inertia_kg_m2 = node.GetDouble("inertia_kg_m2");
  p.linear_damping_n_s_per_m = node.GetDouble("linear_damping_n_s_per_m");
  p.angular_damping_n_m_s_per_rad = node.GetDouble("angular_damping_n_m_s_per_rad");
  p.tension_min_n = node.GetDouble("tension_min_n");
  p.tension_max_n = node.GetDouble("tension_max_n");
  p.slider_speed_limit_m_per_s = node.GetDouble("slider_speed_limit_m_per_s");
  node.RejectUnreadFields();
  const auto problems = FindParameterProblems(p);
  if (!problems.empty()) node.Fail(problems.front().field, problems.front().expectation);
  return p;
}

// True when `period` is a whole multiple (at least 1) of `step`, up to rounding.
bool IsMultiple(double period, double step) {
  const double ratio = period / step;
  return ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) < 1e-9 * ratio;
}

// Periods of the simulation: dt_d of eq. (1) (1 ms by default) in [10 us, 10 ms], so that a
// reference of kMaxReferenceS takes at most 60 million steps and the slider clamp still updates at
// 100 Hz; the control and log periods (50 and 10 ms by default) at most 1 s.
constexpr double kMinDynamicsPeriodS = 1e-5;
constexpr double kMaxDynamicsPeriodS = 1e-2;
constexpr double kMaxSamplingPeriodS = 1.0;

double ReadPeriod(const systems::ConfigNode& node, const std::string& key, double min_s, double max_s) {
  const double value = node.GetDouble(key);
  if (!(value >= min_s && value <= max_s)) {
    std::ostringstream range;
    range << "a period in [" << min_s << ", " << max_s << "] s";
    node.Fail(key, range.str());
  }
  return value;
}

SimulationConfig ReadSimulation(const systems::ConfigNode& node) {
  SimulationConfig s;
  s.dynamics_period_s = ReadPeriod(node, "dynamics_period_s", kMinDynamicsPeriodS, kMaxDynamicsPeriodS);
  s.control_period_s = ReadPeriod(node, "control_period_s", s.dynamics_period_s, kMaxSamplingPeriodS);
  if (!IsMultiple(s.control_period_s, s.dynamics_period_s)) {
    node.Fail("control_period_s", "a whole multiple of dynamics_period_s");
  }
  s.log_period_s = ReadPeriod(node, "log_period_s", s.dynamics_period_s, kMaxSamplingPeriodS);
  if (!IsMultiple(s.log_period_s, s.dynamics_period_s))
    node.Fail("log_period_s", "a whole multiple of dynamics_period_s");
  const std::string integrator = node.GetString("integrator");
  if (integrator == "rk4") {
    s.integrator.type = systems::IntegratorType::kRungeKutta4;
  } else if (integrator == "cvode-bdf") {
    s.integrator.type = systems::IntegratorType::kCvodeBdf;
  } else if (integrator == "cvode-adams") {
    s.integrator.type = systems::IntegratorType::kCvodeAdams;
  } else {
    node.Fail("integrator", "one of rk4, cvode-bdf, cvode-adams");
  }
  s.integrator.fixed_step_s = s.dynamics_period_s;
  s.integrator.relative_tolerance = ReadPositive(node, "relative_tolerance", "");
  s.integrator.absolute_tolerance = ReadPositive(node, "absolute_tolerance", "");
  node.RejectUnreadFields();
  return s;
}

NoiseConfig ReadNoise(const systems::ConfigNode& node) {
  NoiseConfig n;
  const double position = ReadNonNegative(node, "position_sigma_m", "m");
  const double angle = ReadNonNegative(node, "angle_sigma_rad", "rad");
  const double velocity = ReadNonNegative(node, "velocity_sigma_m_per_s", "m/s");
  const double rate = ReadNonNegative(node, "angular_velocity_sigma_rad_per_s", "rad/s");
  n.sigmas << position, position, angle, velocity, velocity, rate;
  node.RejectUnreadFields();
  return n;
}

// Limits of the reference trajectories, checked before anything is drawn or allocated. The default
// robot's references run through 4 waypoints 0.08-0.15 m apart at 0.1 m/s peak speed: about 5 s,
// 100 control steps, inside a 0.86 m frame.
// - At most 100 waypoints: 25 times the default. Each evaluation of the reference (every dynamics
//   step) finds its segment by a linear search, and one draw tries each waypoint up to 100 times
//   and tests the path every 2 mm; at 100 waypoints a draw takes milliseconds (measured: 1-40 ms,
//   0.2 s for 10,000 failed attempts), at 100,000 the reference alone lasts a day.
// - Spacing at least 1 mm (the measurement noise's sigma: closer waypoints shape nothing a
//   controller can follow, and the curve rejects coincident ones) and at most the frame side (a
//   longer step always leaves the frame).
// - Peak speed in [1 mm/s, 1 m/s]: 1 m/s is 10 times the default and crosses the frame in under a
//   second; the platform cannot follow much faster (with 1 N s/m damping its top speed under the
//   tension limits is a few m/s), and below 1 mm/s a reference is a set point lasting minutes.
// - Every reference must last at least one control and one log period, so that an episode has a
//   step and its log two samples: the path is at least the chords, (waypoints - 1) times the
//   smallest spacing, traversed no faster than the peak speed.
// - And at most kMaxReferenceS: the chord-length timing gives the untimed curve a speed of at most
//   5 (Catmull-Rom tangents are at most 1, the middle Bezier leg at most 5/3 of the chord), so a
//   reference lasts at most 5 (waypoints - 1) spacing_max / peak speed.
// - At most 10,000 attempts (10 times the default) per seed before the draw gives up.
constexpr int kMaxWaypoints = 100;
constexpr double kMinSpacingM = 1e-3;
constexpr double kMinPeakSpeedMPerS = 1e-3;
constexpr double kMaxPeakSpeedMPerS = 1.0;
constexpr double kMaxReferenceS = 600.0;  // 120 times the default's 5 s
constexpr int kMaxAttempts = 10000;

TrajectoryConfig ReadTrajectory(const systems::ConfigNode& node, const CdprParameters& robot,
                                const SimulationConfig& simulation) {
  TrajectoryConfig t;
  t.num_waypoints = node.GetInt("waypoints", 2, kMaxWaypoints);
  const auto spacing = node.GetDoubles("waypoint_spacing_m", 2);
  if (!(spacing[0] >= kMinSpacingM && spacing[0] <= spacing[1] && spacing[1] <= robot.frame_side_m)) {
    node.Fail("waypoint_spacing_m",
              "[min, max] with " + ParameterText(kMinSpacingM) + " <= min <= max <= robot.frame_side_m (m)");
  }
  t.spacing_min_m = spacing[0];
  t.spacing_max_m = spacing[1];
  t.peak_speed_m_per_s = node.GetDouble("peak_speed_m_per_s");
  if (!(t.peak_speed_m_per_s >= kMinPeakSpeedMPerS && t.peak_speed_m_per_s <= kMaxPeakSpeedMPerS)) {
    node.Fail("peak_speed_m_per_s",
              "a speed in [" + ParameterText(kMinPeakSpeedMPerS) + ", " + ParameterText(kMaxPeakSpeedMPerS) + "] m/s");
  }
  const double segments = t.num_waypoints - 1.0;
  const double shortest_s = segments * t.spacing_min_m / t.peak_speed_m_per_s;
  const double needed_s = std::max(simulation.control_period_s, simulation.log_period_s);
  if (!(shortest_s >= needed_s)) {
    node.Fail("peak_speed_m_per_s", "a speed at which every reference lasts one control and one log period (" +
                                        ParameterText(needed_s) +
                                        " s), but (waypoints - 1) * waypoint_spacing_m[0] / peak_speed_m_per_s = " +
                                        ParameterText(shortest_s) + " s");
  }
  const double longest_s = 5.0 * segments * t.spacing_max_m / t.peak_speed_m_per_s;
  if (!(longest_s <= kMaxReferenceS)) {
    node.Fail("peak_speed_m_per_s", "a speed at which no reference lasts more than " + ParameterText(kMaxReferenceS) +
                                        " s, but 5 * (waypoints - 1) * waypoint_spacing_m[1] / peak_speed_m_per_s = " +
                                        ParameterText(longest_s) + " s");
  }
  t.kappa_margin = node.GetDouble("kappa_margin");
  // Holding the platform at rest needs tensions tau = alpha z within [tension_min, tension_max],
  // which exist exactly when kappa >= tension_min / tension_max: below it a reference could
  // pass where no admissible tensions hold the platform.
  const double static_limit = robot.tension_min_n / robot.tension_max_n;
  if (!(t.kappa_margin >= static_limit && t.kappa_margin < 1.0)) {
    node.Fail("kappa_margin", "a margin in [tension_min_n / tension_max_n, 1) = [" + std::to_string(static_limit) +
                                  ", 1), where the fixed robot can hold the platform at rest");
  }
  t.workspace_margin_m = ReadNonNegative(node, "workspace_margin_m", "m");
  if (!(2.0 * t.workspace_margin_m < robot.frame_side_m)) {
    node.Fail("workspace_margin_m", "a margin below half of robot.frame_side_m");
  }
  t.max_attempts = node.GetInt("max_attempts", 1, kMaxAttempts);
  node.RejectUnreadFields();
  return t;
}

ComputedTorqueGains ReadController(const systems::ConfigNode& node) {
  ComputedTorqueGains g;
  const auto kp = node.GetDoubles("position_gain_per_s2", 3);
  const auto kd = node.GetDoubles("velocity_gain_per_s", 3);
  for (int i = 0; i < 3; ++i) {
    if (!(kp[i] >= 0.0)) node.Fail("position_gain_per_s2", "gains >= 0 (1/s^2)");
    if (!(kd[i] >= 0.0)) node.Fail("velocity_gain_per_s", "gains >= 0 (1/s)");
    g.position_gain_per_s2[i] = kp[i];
    g.velocity_gain_per_s[i] = kd[i];
  }
  node.RejectUnreadFields();
  return g;
}

}  // namespace

RobotDeviations ReadRobotDeviations(const systems::ConfigNode& node, const CdprParameters& robot,
                                    const SimulationConfig& simulation, const RobotDeviations& start) {
  RobotDeviations d = start;
  for (const DeviationField& field : DeviationFields()) {
    if (node.Has(field.name)) *field.of(&d) = node.GetDouble(field.name);
  }
  if (node.Has("cables")) {
    const auto cables = node.GetMaps("cables");
    if (cables.size() != kNumCables) node.Fail("cables", "a list of 4 cables, in the order of robot.cables");
    for (int i = 0; i < kNumCables; ++i) {
      if (cables[i].Has("rail_offset_m")) d.rail_offsets_m[i] = ReadPoint(cables[i], "rail_offset_m");
      if (cables[i].Has("attachment_offset_m")) d.attachment_offsets_m[i] = ReadPoint(cables[i], "attachment_offset_m");
      cables[i].RejectUnreadFields();
    }
  }
  node.RejectUnreadFields();
  const auto problems = FindDeviationProblems(robot, d, simulation.dynamics_period_s);
  if (!problems.empty()) node.Fail(problems.front().field, problems.front().expectation);
  return d;
}

CdprConfig ReadCdprConfig(const systems::ConfigFile& file) {
  CdprConfig config;
  config.source = file.path();
  config.robot = ReadRobot(file.Section("robot"));
  config.simulation = ReadSimulation(file.Section("simulation"));
  if (const std::optional<ParameterProblem> platform =
          FindPlatformIntegrationProblem(config.robot, config.simulation)) {
    file.Section("robot").Fail(platform->field, platform->expectation);
  }
  config.noise = ReadNoise(file.Section("noise"));
  config.trajectory = ReadTrajectory(file.Section("trajectory"), config.robot, config.simulation);
  config.controller = ReadController(file.Section("controller"));
  if (file.HasSection("true_robot")) {
    const systems::ConfigNode section = file.Section("true_robot");
    config.true_robot = ReadRobotDeviations(section, config.robot, config.simulation);
    if (const std::string lag = FindActuatorLagProblem(config); !lag.empty()) {
      section.Fail("actuator_time_constant_s", lag);
    }
    if (const std::string cables = FindCableIntegrationProblem(config); !cables.empty()) {
      section.Fail("cable_axial_stiffness_n", cables);
    }
    const CdprParameters truth = TrueParameters(config.robot, config.true_robot);
    if (const std::optional<ParameterProblem> platform = FindPlatformIntegrationProblem(truth, config.simulation)) {
      section.Fail(platform->field == "mass_kg" ? "mass_scale" : "inertia_scale",
                   "a simulated platform with " + platform->expectation);
    }
  }
  return config;
}

std::string FindCableIntegrationProblem(const CdprConfig& config) {
  const systems::IntegratorConfig& integrator = config.simulation.integrator;
  if (!config.true_robot.HasElasticCables() || integrator.type != systems::IntegratorType::kRungeKutta4) return "";
  const CdprParameters truth = TrueParameters(config.robot, config.true_robot);
  const double omega = FastestCableFrequency(config.true_robot.cables, truth.mass_kg, 0.1 * truth.frame_side_m);
  if (omega * integrator.fixed_step_s <= 2.5) return "";
  std::ostringstream text;
  text << "elastic cables whose fastest mode is at " << omega << " rad/s need simulation.integrator cvode-bdf (rk4 at "
       << integrator.fixed_step_s << " s is stable below " << 2.78 / integrator.fixed_step_s
       << " rad/s), or softer cables or heavier winches";
  return text.str();
}

std::optional<ParameterProblem> FindPlatformIntegrationProblem(const CdprParameters& robot,
                                                               const SimulationConfig& simulation) {
  const systems::IntegratorConfig& integrator = simulation.integrator;
  if (integrator.type != systems::IntegratorType::kRungeKutta4) return std::nullopt;
  const double h = integrator.fixed_step_s;
  struct Mode {
    const char* field;
    const char* what;
    double inertia, damping;
    const char* unit;
  };
  for (const Mode& mode :
       {Mode{"mass_kg", "a mass", robot.mass_kg, robot.linear_damping_n_s_per_m, "kg"},
        Mode{"inertia_kg_m2", "an inertia", robot.inertia_kg_m2, robot.angular_damping_n_m_s_per_rad, "kg m^2"}}) {
    if (h * mode.damping <= 2.5 * mode.inertia) continue;
    std::ostringstream text;
    text << mode.what << " of at least " << h * mode.damping / 2.5 << " " << mode.unit
         << " (its damping makes a mode of " << mode.damping / mode.inertia << " 1/s, which rk4 at " << h
         << " s follows only below " << 2.78 / h << " 1/s), or simulation.integrator cvode-bdf";
    return ParameterProblem{mode.field, text.str()};
  }
  return std::nullopt;
}

std::string FindActuatorLagProblem(const CdprConfig& config) {
  const systems::IntegratorConfig& integrator = config.simulation.integrator;
  const double time_constant_s = config.true_robot.actuator_time_constant_s;
  if (!(time_constant_s > 0.0) || integrator.type != systems::IntegratorType::kRungeKutta4) return "";
  if (integrator.fixed_step_s <= 2.5 * time_constant_s) return "";
  std::ostringstream text;
  text << "an actuator lag of " << time_constant_s << " s needs simulation.integrator cvode-bdf (rk4 at "
       << integrator.fixed_step_s << " s is stable for time constants above " << integrator.fixed_step_s / 2.78
       << " s), or a time constant of at least " << integrator.fixed_step_s / 2.5 << " s, or none";
  return text.str();
}

std::string FindIntegratorProblem(const CdprConfig& config) {
  if (const std::optional<ParameterProblem> platform =
          FindPlatformIntegrationProblem(TrueParameters(config.robot, config.true_robot), config.simulation)) {
    return "the simulated platform's " + platform->field + " (true_robot's scales applied): expected " +
           platform->expectation;
  }
  const std::string lag = FindActuatorLagProblem(config);
  return lag.empty() ? FindCableIntegrationProblem(config) : lag;
}

std::string FindTrueRobotProblem(const CdprConfig& config) {
  const auto problems = FindDeviationProblems(config.robot, config.true_robot, config.simulation.dynamics_period_s);
  if (!problems.empty()) return "true_robot." + problems.front().field + ": " + problems.front().expectation;
  return FindIntegratorProblem(config);
}

CdprConfig LoadCdprConfig(const std::string& path) { return ReadCdprConfig(systems::ConfigFile::Load(path)); }

}  // namespace rcdpr::cdpr
