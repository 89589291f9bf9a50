#include "cdpr/model/robot_deviations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "systems/math/constants.h"

namespace rcdpr::cdpr {
namespace {

// Far beyond what a robot deviates by, and small enough to keep the simulation meaningful.
constexpr double kMaxScale = 100.0;
constexpr double kMaxOffsetM = 0.1;
constexpr double kMaxDelayS = 10.0;

bool WholeMultiple(double value, double step) {
  const double ratio = value / step;
  return std::abs(ratio - std::round(ratio)) < 1e-9 * std::max(1.0, ratio);
}

}  // namespace

std::array<Eigen::Vector2d, kNumCables> RobotDeviations::ZeroOffsets() {
  std::array<Eigen::Vector2d, kNumCables> offsets;
  offsets.fill(Eigen::Vector2d::Zero());
  return offsets;
}

bool RobotDeviations::ChangesParameters() const {
  bool offsets = false;
  for (int i = 0; i < kNumCables; ++i) {
    offsets = offsets || !rail_offsets_m[i].isZero(0.0) || !attachment_offsets_m[i].isZero(0.0);
  }
  return offsets || mass_scale != 1.0 || inertia_scale != 1.0 || linear_damping_scale != 1.0 ||
         angular_damping_scale != 1.0 || slider_speed_scale != 1.0;
}

bool RobotDeviations::HasActuatorDynamics() const {
  return actuator_delay_s > 0.0 || actuator_rate_limit_n_per_s > 0.0 || actuator_time_constant_s > 0.0;
}

bool RobotDeviations::IsNominal() const {
  return !ChangesParameters() && !HasActuatorDynamics() && !HasElasticCables() && !HasMeasurementDelay();
}

const std::vector<DeviationField>& DeviationFields() {
  static const std::vector<DeviationField> fields = {
      {"mass_scale", [](RobotDeviations* d) { return &d->mass_scale; }},
      {"inertia_scale", [](RobotDeviations* d) { return &d->inertia_scale; }},
      {"linear_damping_scale", [](RobotDeviations* d) { return &d->linear_damping_scale; }},
      {"angular_damping_scale", [](RobotDeviations* d) { return &d->angular_damping_scale; }},
      {"slider_speed_scale", [](RobotDeviations* d) { return &d->slider_speed_scale; }},
      {"actuator_delay_s", [](RobotDeviations* d) { return &d->actuator_delay_s; }},
      {"actuator_rate_limit_n_per_s", [](RobotDeviations* d) { return &d->actuator_rate_limit_n_per_s; }},
      {"actuator_time_constant_s", [](RobotDeviations* d) { return &d->actuator_time_constant_s; }},
      {"cable_axial_stiffness_n", [](RobotDeviations* d) { return &d->cables.axial_stiffness_n; }},
      {"cable_damping_n_s_per_m", [](RobotDeviations* d) { return &d->cables.damping_n_s_per_m; }},
      {"winch_mass_kg", [](RobotDeviations* d) { return &d->cables.winch_mass_kg; }},
      {"winch_damping_n_s_per_m", [](RobotDeviations* d) { return &d->cables.winch_damping_n_s_per_m; }},
      {"measurement_delay_s", [](RobotDeviations* d) { return &d->measurement_delay_s; }}};
  return fields;
}

double* FindDeviationField(RobotDeviations* deviations, const std::string& name) {
  for (const DeviationField& field : DeviationFields()) {
    if (name == field.name) return field.of(deviations);
  }
  return nullptr;
}

bool IsOffsetSize(const std::string& name) { return name == "rail_offset_m" || name == "attachment_offset_m"; }

bool IsVariedDeviation(const std::string& name) {
  RobotDeviations probe;
  return IsOffsetSize(name) || FindDeviationField(&probe, name) != nullptr;
}

std::string VariedDeviationNames() {
  std::string names = "rail_offset_m, attachment_offset_m";
  for (const DeviationField& field : DeviationFields()) names += std::string(", ") + field.name;
  return names;
}

void SetVariedDeviation(RobotDeviations* deviations, const std::string& name, double value,
                        const std::array<Eigen::Vector2d, kNumCables>& directions) {
  if (IsOffsetSize(name)) {
    auto& offsets = name == "rail_offset_m" ? deviations->rail_offsets_m : deviations->attachment_offsets_m;
    for (int i = 0; i < kNumCables; ++i) offsets[i] += value * directions[i];
    return;
  }
  double* field = FindDeviationField(deviations, name);
  if (field == nullptr) throw std::invalid_argument("SetVariedDeviation: no varied deviation '" + name + "'");
  *field = value;
}

std::array<Eigen::Vector2d, kNumCables> DrawCableDirections(systems::RandomGenerator* generator) {
  std::array<Eigen::Vector2d, kNumCables> directions;
  for (Eigen::Vector2d& direction : directions) {
    const double angle = 2.0 * systems::kPi * generator->Uniform();
    direction = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return directions;
}

CdprParameters TrueParameters(const CdprParameters& nominal, const RobotDeviations& d) {
  CdprParameters p = nominal;
  p.mass_kg *= d.mass_scale;
  p.inertia_kg_m2 *= d.inertia_scale;
  p.linear_damping_n_s_per_m *= d.linear_damping_scale;
  p.angular_damping_n_m_s_per_rad *= d.angular_damping_scale;
  p.slider_speed_limit_m_per_s *= d.slider_speed_scale;
  for (int i = 0; i < kNumCables; ++i) {
    p.cables[i].rail_origin_m += d.rail_offsets_m[i];
    p.cables[i].attachment_m += d.attachment_offsets_m[i];
  }
  return p;
}

std::vector<ParameterProblem> FindDeviationProblems(const CdprParameters& nominal, const RobotDeviations& d,
                                                    double dynamics_period_s) {
  std::vector<ParameterProblem> problems;
  const auto require = [&problems](bool ok, const std::string& field, const std::string& expectation) {
    if (!ok) problems.push_back({field, expectation});
  };
  const auto scale = [&](double value, const char* field) {
    require(value > 0.0 && value <= kMaxScale, field, "a scale in (0, 100]");
  };
  scale(d.mass_scale, "mass_scale");
  scale(d.inertia_scale, "inertia_scale");
  require(d.linear_damping_scale >= 0.0 && d.linear_damping_scale <= kMaxScale, "linear_damping_scale",
          "a scale in [0, 100]");
  require(d.angular_damping_scale >= 0.0 && d.angular_damping_scale <= kMaxScale, "angular_damping_scale",
          "a scale in [0, 100]");
  scale(d.slider_speed_scale, "slider_speed_scale");
  for (int i = 0; i < kNumCables; ++i) {
    require(d.rail_offsets_m[i].allFinite() && d.rail_offsets_m[i].cwiseAbs().maxCoeff() <= kMaxOffsetM,
            "rail_offsets_m", "offsets of at most 0.1 m per coordinate");
    require(d.attachment_offsets_m[i].allFinite() && d.attachment_offsets_m[i].cwiseAbs().maxCoeff() <= kMaxOffsetM,
            "attachment_offsets_m", "offsets of at most 0.1 m per coordinate");
  }
  const auto delay = [&](double value, const char* field) {
    require(value >= 0.0 && value <= kMaxDelayS && WholeMultiple(value, dynamics_period_s), field,
            "a delay in [0, 10] s that is a whole multiple of simulation.dynamics_period_s");
  };
  delay(d.actuator_delay_s, "actuator_delay_s");
  delay(d.measurement_delay_s, "measurement_delay_s");
  require(d.actuator_rate_limit_n_per_s >= 0.0 && std::isfinite(d.actuator_rate_limit_n_per_s),
          "actuator_rate_limit_n_per_s", "a rate >= 0 N/s (0: none)");
  require(d.actuator_time_constant_s >= 0.0 && d.actuator_time_constant_s <= kMaxDelayS, "actuator_time_constant_s",
          "a time constant in [0, 10] s (0: none)");
  const ElasticCables& c = d.cables;
  require(c.axial_stiffness_n >= 0.0 && std::isfinite(c.axial_stiffness_n), "cable_axial_stiffness_n",
          "an axial stiffness EA >= 0 N (0: rigid cables)");
  require(c.damping_n_s_per_m >= 0.0 && std::isfinite(c.damping_n_s_per_m), "cable_damping_n_s_per_m",
          "a damping >= 0 N s/m");
  require(!d.HasElasticCables() || (c.winch_mass_kg > 0.0 && std::isfinite(c.winch_mass_kg)), "winch_mass_kg",
          "a winch mass > 0 kg for elastic cables (the drum's inertia over its radius squared)");
  require(c.winch_damping_n_s_per_m >= 0.0 && std::isfinite(c.winch_damping_n_s_per_m), "winch_damping_n_s_per_m",
          "a damping >= 0 N s/m");
  // The scales above keep the true robot's mass, inertia, damping and speed valid; what is left
  // for the offsets to break is the geometry.
  for (const ParameterProblem& problem : FindParameterProblems(TrueParameters(nominal, d))) {
    problems.push_back(
        {"cables", "offsets that keep the true robot valid (" + problem.field + ": " + problem.expectation + ")"});
  }
  return problems;
}

int DelaySteps(double delay_s, double dynamics_period_s) {
  return static_cast<int>(std::lround(delay_s / dynamics_period_s));
}

}  // namespace rcdpr::cdpr
