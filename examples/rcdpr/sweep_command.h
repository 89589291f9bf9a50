#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr sweep`: trains several agents and seeds into one folder tree (experiments::RunSweep); see
// its --help.
int RunSweep(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
