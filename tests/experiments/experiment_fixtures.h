#pragma once

#include <string>

#include "experiments/config/experiment_config.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::test {

// The shipped configuration and trained policies, as the experiments tests use them.
inline const experiments::ExperimentConfig& ShippedExperimentConfig() {
  static const experiments::ExperimentConfig config = experiments::LoadExperimentConfig(ConfigPath("default.yaml"));
  return config;
}
inline std::string ShippedPolicies() { return std::string(RCDPR_SOURCE_DIR) + "/examples/policies"; }

}  // namespace rcdpr::test
