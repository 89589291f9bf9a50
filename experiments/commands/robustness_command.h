#pragma once

#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// `<program> robustness`: the controllers of `registry` on the same seeded references at every
// level of a robustness study (see its --help): prints the tables and the verdicts of
// FormatRobustnessReport, writes robustness.csv, verdicts.csv and a figure per axis. Returns the
// exit status; throws UsageError for a wrong command line and std::exception for anything else.
int RunRobustnessCommand(const std::string& program, const ControllerRegistry& registry,
                         const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
