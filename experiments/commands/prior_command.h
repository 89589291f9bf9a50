#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// `<program> prior`: the slider prior of one desired pose; see its --help. Throws UsageError for a
// wrong command line.
int RunPriorCommand(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
