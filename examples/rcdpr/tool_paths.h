#pragma once

#include <string>

namespace rcdpr::tool {

// The shipped file `relative` (e.g. "config/default.yaml", "policies/"): next to an installed
// tool in <prefix>/share/rcdpr/, else in the source tree's examples/ folder.
std::string ShippedPath(const std::string& relative);

}  // namespace rcdpr::tool
