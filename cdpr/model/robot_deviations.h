#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cdpr/model/cdpr_parameters.h"
#include "cdpr/model/elastic_cable.h"
#include "systems/framework/random_generator.h"

namespace rcdpr::cdpr {

// How the simulated ("true") robot differs from the nominal robot (CdprParameters) that the
// controllers, the slider priors and the observations believe. Every default means no difference,
// and a closed loop of a nominal robot is built exactly as without this (the same diagram, the
// same numbers to the last bit).
//   Parameter errors: the platform's mass and inertia (scales), its viscous damping (scales), the
//     sliders' speed limit (a scale), the rails' origins (world frame) and the cables' attachment
//     points (body frame) offset per cable.
//   Tension actuators, between the commanded tensions (after the limits) and the cables: a pure
//     delay (a whole number of dynamics periods), a rate limit, a first-order lag, in this order.
//   Elastic cables: each an axial spring-damper of stiffness EA / L0 and damping c, its rest length
//     L0 reeled by a winch of effective mass m_w and friction b_w under the commanded tension
//     (ElasticCables), so that the commanded tension is no longer applied exactly.
//   Sensing: a pure delay of the measured pose and velocity.
struct RobotDeviations {
  double mass_scale = 1.0;
  double inertia_scale = 1.0;
  double linear_damping_scale = 1.0;
  double angular_damping_scale = 1.0;
  double slider_speed_scale = 1.0;
  std::array<Eigen::Vector2d, kNumCables> rail_offsets_m = ZeroOffsets();
  std::array<Eigen::Vector2d, kNumCables> attachment_offsets_m = ZeroOffsets();

  double actuator_delay_s = 0.0;
  double actuator_rate_limit_n_per_s = 0.0;  // 0: no limit
  double actuator_time_constant_s = 0.0;     // 0: no lag

  ElasticCables cables;  // axial_stiffness_n (EA) 0: rigid cables

  double measurement_delay_s = 0.0;

  static std::array<Eigen::Vector2d, kNumCables> ZeroOffsets();

  bool ChangesParameters() const;
  bool HasActuatorDynamics() const;
  bool HasElasticCables() const { return cables.axial_stiffness_n > 0.0; }
  bool HasMeasurementDelay() const { return measurement_delay_s > 0.0; }
  bool IsNominal() const;
};

// A scalar field of RobotDeviations by its name in the configuration's "true_robot" section (every
// field but the per-cable offsets): what a robustness study varies.
struct DeviationField {
  const char* name;
  double* (*of)(RobotDeviations* deviations);
};
const std::vector<DeviationField>& DeviationFields();
// The field named `name` of `deviations`, or nullptr when no scalar field has that name.
double* FindDeviationField(RobotDeviations* deviations, const std::string& name);

// What a robustness study or a training's randomisation varies, by name: every scalar field
// (DeviationFields) and the sizes of the per-cable offsets, "rail_offset_m" and
// "attachment_offset_m" (every cable's rail origin, or attachment point, moved by the size along a
// direction of its own).
bool IsOffsetSize(const std::string& name);
bool IsVariedDeviation(const std::string& name);
// Their names, comma-separated (offset sizes first), for error messages.
std::string VariedDeviationNames();
// Sets the varied deviation `name` (IsVariedDeviation) of `deviations` to `value`: a scalar field,
// or an offset size added to each cable's offset along `directions`.
void SetVariedDeviation(RobotDeviations* deviations, const std::string& name, double value,
                        const std::array<Eigen::Vector2d, kNumCables>& directions);

// A unit direction per cable, uniform in angle (one Uniform() draw of `generator` each): where an
// offset of a drawn or given size points.
std::array<Eigen::Vector2d, kNumCables> DrawCableDirections(systems::RandomGenerator* generator);

// The true robot's parameters: `nominal` with the parameter errors of `deviations` applied.
CdprParameters TrueParameters(const CdprParameters& nominal, const RobotDeviations& deviations);

// Every problem of `deviations` for a robot simulated every `dynamics_period_s`: scales and
// offsets that are not finite or not positive, delays that are not whole multiples of the period,
// elastic cables without a winch mass, and offsets that make the true robot invalid
// (FindParameterProblems, reported at "cables"). Fields as named in the configuration's
// "true_robot" section.
std::vector<ParameterProblem> FindDeviationProblems(const CdprParameters& nominal, const RobotDeviations& deviations,
                                                    double dynamics_period_s);

// The number of dynamics periods in `delay_s` (which FindDeviationProblems checked is a whole
// multiple).
int DelaySteps(double delay_s, double dynamics_period_s);

}  // namespace rcdpr::cdpr
