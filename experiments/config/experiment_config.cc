#include "experiments/config/experiment_config.h"

namespace rcdpr::experiments {

ExperimentConfig LoadExperimentConfig(const std::string& path) {
  const systems::ConfigFile file = systems::ConfigFile::Load(path);
  ExperimentConfig config;
  config.cdpr = cdpr::ReadCdprConfig(file);
  config.prior = optim::ReadPriorConfig(file);
  config.learning = experiments::ReadLearningConfig(file);
  file.RejectUnreadSections();
  return config;
}

}  // namespace rcdpr::experiments
