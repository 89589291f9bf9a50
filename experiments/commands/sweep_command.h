#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// `<program> sweep`: trains several agents and seeds into one folder tree (RunSweep), locally or on
// MPI ranks; see its --help. Throws UsageError for a wrong command line.
int RunSweepCommand(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
