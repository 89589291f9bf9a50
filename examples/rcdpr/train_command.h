#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr train`: trains one agent of Table I; see its --help.
int RunTrain(const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
