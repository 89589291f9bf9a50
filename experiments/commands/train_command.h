#pragma once

#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// `<program> train`: trains one agent of Table I (TrainAgent), or with --teacher a student of one of
// `registry`'s controllers (TrainImitation), into a folder; see its --help. Throws UsageError for a
// wrong command line.
int RunTrainCommand(const std::string& program, const ControllerRegistry& registry,
                    const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
