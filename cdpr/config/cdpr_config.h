#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/model/cdpr_parameters.h"
#include "cdpr/model/robot_deviations.h"
#include "systems/analysis/integrator_config.h"
#include "systems/config/config_file.h"

namespace rcdpr::cdpr {

// How a closed-loop run is simulated: the dynamics period dt_d of eq. (1) (also the RK4 step), the
// control period, the integrator and how often the state is logged.
struct SimulationConfig {
  double dynamics_period_s = 1e-3;
  double control_period_s = 0.05;
  systems::IntegratorConfig integrator;
  double log_period_s = 0.01;
};

// Standard deviations of the measurement noise: [x m, y m, phi rad, x' m/s, y' m/s, phi' rad/s].
struct NoiseConfig {
  Eigen::Matrix<double, 6, 1> sigmas = Eigen::Matrix<double, 6, 1>::Zero();
};

// Everything a configuration file says about the robot and its closed loop.
struct CdprConfig {
  std::string source;  // the file it was read from
  CdprParameters robot;
  SimulationConfig simulation;
  NoiseConfig noise;
  TrajectoryConfig trajectory;
  ComputedTorqueGains controller;
  // How the simulated robot differs from `robot` (the optional section "true_robot"; absent: not
  // at all).
  RobotDeviations true_robot;
};

// Reads the sections "robot", "simulation", "noise", "trajectory" and "controller", and the
// optional "true_robot". Every field of the first five is required, every field of "true_robot"
// optional (its defaults: no deviation; see RobotDeviations for the fields); unknown fields, wrong
// types and invalid values (see FindParameterProblems and FindDeviationProblems; also a control or
// log period that is not a whole multiple of the dynamics period) throw ConfigError naming file,
// line and field.
CdprConfig ReadCdprConfig(const systems::ConfigFile& file);
// A "true_robot" section (`node`) for `robot` simulated with `simulation`: every field optional
// (absent: its value in `start`), unknown fields and FindDeviationProblems' problems throw
// ConfigError naming the field.
RobotDeviations ReadRobotDeviations(const systems::ConfigNode& node, const CdprParameters& robot,
                                    const SimulationConfig& simulation, const RobotDeviations& start = {});
// Elastic cables make the simulation stiff: their fastest mode (FastestCableFrequency, for a cable
// a tenth of the frame long) is far above the platform's. CVODE's BDF resolves it on its own; RK4
// with step h is stable only below 2.78 / h rad/s (its stability interval on the imaginary axis),
// 2.8 krad/s at 1 ms. The problem of `config`'s integrator with its true robot's cables, or an
// empty string: RK4 with elastic cables whose mode is above 2.5 / h.
std::string FindCableIntegrationProblem(const CdprConfig& config);
// The platform's damping is a mode of rate c / m (c / I for the rotation): RK4 with step h follows
// it only for h c / m below 2.78, so it needs m >= h c / 2.5 (and I likewise; 4e-6 kg m^2 for the
// default damping at 1 ms; a tiny inertia made the integrator fail instead). The problem (field of
// the robot section and expectation) of `robot` under `simulation`'s integrator, if any.
std::optional<ParameterProblem> FindPlatformIntegrationProblem(const CdprParameters& robot,
                                                               const SimulationConfig& simulation);
// The tension actuators' first-order lag is continuous state with the eigenvalue -1 / T: RK4 with
// step h is stable only for h / T below 2.78 (its stability interval on the real axis), so it
// needs T >= h / 2.5 (0.4 ms at 1 ms), where CVODE's BDF takes any T. The problem, or an empty string.
std::string FindActuatorLagProblem(const CdprConfig& config);
// The first of the problems above (the platform's of the simulated robot, true_robot's scales
// applied, then the lag's, then the cables'), or an empty string. Every ClosedLoop checks it.
std::string FindIntegratorProblem(const CdprConfig& config);

// The first problem of config.true_robot, or an empty string: FindDeviationProblems' first
// ("true_robot.<field>: <expectation>"), else FindIntegratorProblem's.
std::string FindTrueRobotProblem(const CdprConfig& config);

// Loads `path` and reads it as above. Other sections belong to other modules (the slider priors,
// learning) and are not checked here; a tool that reads the whole file calls RejectUnreadSections
// on the ConfigFile after every module read its part.
CdprConfig LoadCdprConfig(const std::string& path);

}  // namespace rcdpr::cdpr
