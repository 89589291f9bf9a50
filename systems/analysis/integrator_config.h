#pragma once

namespace rcdpr::systems {

// Which integrator a Simulator uses between event times, and its settings: what a configuration
// file says about integration (so that reading one needs no simulator).
enum class IntegratorType { kCvodeBdf, kCvodeAdams, kRungeKutta4 };

struct IntegratorConfig {
  IntegratorType type = IntegratorType::kCvodeBdf;
  double relative_tolerance = 1e-6;  // CVODE
  double absolute_tolerance = 1e-8;  // CVODE
  double max_step_s = 0.0;           // CVODE: 0 means no limit
  long max_steps_per_interval = 100000;
  double fixed_step_s = 1e-3;  // RK4
  // RK4, and systems without continuous state: a witness crossing is located by bisection to a
  // bracket at most this wide, and the step ends at its right end (CVODE locates roots itself,
  // to about 100 machine epsilons of the time).
  double witness_time_tolerance_s = 1e-10;
};

}  // namespace rcdpr::systems
