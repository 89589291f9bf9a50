#pragma once

#include <string>

#include "learning/learning_config.h"
#include "optim/prior_config.h"
#include "systems/cdpr/cdpr_config.h"

namespace rcdpr::tool {

// Everything the rcdpr tool reads from one configuration file; sections nobody reads are errors.
struct ToolConfig {
  systems::CdprConfig cdpr;
  optim::PriorConfig prior;
  learning::LearningConfig learning;
};

ToolConfig LoadToolConfig(const std::string& path);

}  // namespace rcdpr::tool
