#include "experiments/config/experiment_config.h"

namespace rcdpr::experiments {

ExperimentConfig LoadExperimentConfig(const std::string& path) {
  const systems::ConfigFile file = systems::ConfigFile::Load(path);
  ExperimentConfig config;
  config.cdpr = cdpr::ReadCdprConfig(file);
  config.prior = optim::ReadPriorConfig(file);
  config.learning = experiments::ReadLearningConfig(file);
  file.RejectUnreadSections();
  const std::string problem = FindRandomizationProblem(config.cdpr, config.learning.domain_randomization);
  if (!problem.empty()) {
    throw systems::ConfigError(path + ": field 'learning.domain_randomization': expected " + problem);
  }
  return config;
}

}  // namespace rcdpr::experiments
