#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr compare`: the paper's policies and the model-based reference on the same references; see
// its --help.
int RunCompare(const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
