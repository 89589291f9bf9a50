#pragma once

#include "optim/slider_quality.h"
#include "systems/config/config_file.h"

namespace rcdpr::optim {

// Settings of the slider-prior optimisation (the configuration's "prior" section).
struct PriorConfig {
  QualityWeights weights;
  int global_evaluations = 4000;  // objective evaluations of the DIRECT global stage (cold solves)
  int global_starts = 4;          // distinct DIRECT points polished by Ipopt (multistart)
  int global_check_every = 0;     // warm solves between global cross-checks; 0: only on a quality drop
  double quality_drop = 0.05;     // a warm solve worse than the last objective by this runs the global stage
  double ipopt_tolerance = 1e-8;
  int ipopt_max_iterations = 200;
  // How warm solves (from the previous prior along a reference) are made: by WarmInteriorPoint,
  // with Ipopt when it does not converge, or by Ipopt alone (the first stage's solver, about a
  // hundred times slower for the same optima).
  enum class WarmSolver { kInteriorPoint, kIpopt };
  WarmSolver warm_solver = WarmSolver::kInteriorPoint;
};

// Reads section "prior"; every field is required but warm_solver ("interior_point", the default,
// or "ipopt"); errors name file, line and field.
PriorConfig ReadPriorConfig(const systems::ConfigFile& file);

}  // namespace rcdpr::optim
