#pragma once

#include <string>

#include "cdpr/config/cdpr_config.h"
#include "experiments/config/learning_config.h"
#include "optim/prior_config.h"

namespace rcdpr::experiments {

// Everything an experiment reads from one configuration file (examples/config/default.yaml is the
// shipped one): the robot and its simulation, the slider priors, the learning settings. A section
// that none of them reads is an error.
struct ExperimentConfig {
  cdpr::CdprConfig cdpr;
  optim::PriorConfig prior;
  experiments::LearningConfig learning;
};

// Reads `path`; throws systems::ConfigError naming the file, line and field of any problem.
ExperimentConfig LoadExperimentConfig(const std::string& path);

}  // namespace rcdpr::experiments
