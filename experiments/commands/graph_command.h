#pragma once

#include <string>
#include <vector>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// `<program> graph`: the closed-loop diagram of a controller of `registry` as GraphViz text; see
// its --help.
int RunGraphCommand(const std::string& program, const ControllerRegistry& registry,
                    const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
