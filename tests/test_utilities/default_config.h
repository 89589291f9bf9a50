#pragma once

#include <string>

#include "cdpr/config/cdpr_config.h"

namespace rcdpr::test {

// Paths of the shipped configuration files, and the default robot read from them.
inline std::string ConfigPath(const std::string& name) {
  return std::string(RCDPR_SOURCE_DIR) + "/examples/config/" + name;
}
inline cdpr::CdprConfig DefaultConfig() { return cdpr::LoadCdprConfig(ConfigPath("default.yaml")); }

}  // namespace rcdpr::test
