#pragma once

#include <string>

#include "systems/cdpr/cdpr_config.h"

namespace rcdpr::test {

// Paths of the shipped configuration files, and the default robot read from them.
inline std::string ConfigPath(const std::string& name) {
  return std::string(RCDPR_SOURCE_DIR) + "/examples/config/" + name;
}
inline systems::CdprConfig DefaultConfig() { return systems::LoadCdprConfig(ConfigPath("default.yaml")); }

}  // namespace rcdpr::test
