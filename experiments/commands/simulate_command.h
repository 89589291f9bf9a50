#pragma once

#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// `<program> simulate`: one closed-loop run of any controller of `registry` on a seeded reference,
// or an open-loop replay of recorded inputs (see its --help): writes log.csv and trajectory.png,
// prints the summary, and with --expect returns 1 unless every bound holds, so that a simulation
// is a test (rcdpr_add_simulation_test). Throws UsageError for a wrong command line.
int RunSimulateCommand(const std::string& program, const ControllerRegistry& registry,
                       const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
