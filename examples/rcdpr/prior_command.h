#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr prior`: the slider prior of one desired pose; see its --help.
int RunPrior(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
