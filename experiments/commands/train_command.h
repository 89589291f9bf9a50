#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// `<program> train`: trains one agent of Table I (TrainAgent) into a folder; see its --help. Throws
// UsageError for a wrong command line.
int RunTrainCommand(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
