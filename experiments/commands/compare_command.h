#pragma once

#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// `<program> compare`: the controllers of `registry` on the same seeded references (see its
// --help): prints the table of FormatComparisonTable, writes summary.csv, figure8.png and the first
// reference's trajectory logs and figures. Returns the exit status; throws UsageError for a wrong
// command line and std::exception for anything else (RunSubcommands turns both into messages).
int RunCompareCommand(const std::string& program, const ControllerRegistry& registry,
                      const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
