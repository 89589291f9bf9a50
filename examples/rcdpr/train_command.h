#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr train`: trains one agent of Table I (experiments::TrainAgent); see its --help.
int RunTrain(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
