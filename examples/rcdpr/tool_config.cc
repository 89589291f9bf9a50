#include "examples/rcdpr/tool_config.h"

namespace rcdpr::tool {

ToolConfig LoadToolConfig(const std::string& path) {
  const systems::ConfigFile file = systems::ConfigFile::Load(path);
  ToolConfig config;
  config.cdpr = systems::ReadCdprConfig(file);
  config.prior = optim::ReadPriorConfig(file);
  config.learning = learning::ReadLearningConfig(file);
  file.RejectUnreadSections();
  return config;
}

}  // namespace rcdpr::tool
