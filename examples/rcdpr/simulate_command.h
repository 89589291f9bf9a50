#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr simulate`: one closed-loop (or open-loop replay) run; see its --help.
int RunSimulate(const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
