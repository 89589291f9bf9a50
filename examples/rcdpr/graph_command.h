#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr graph`: the closed-loop diagram in GraphViz text; see its --help.
int RunGraph(const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
