// libFuzzer target: the YAML configuration reader, ConfigFile::Parse and the readers of the
// robot and learning sections, and the domain randomisation's check (the rcdpr tool also reads "prior", which needs
// Ipopt and is left out). Every problem must be a ConfigError naming the file; any other exception, a crash, a hang or
// a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cdpr/config/cdpr_config.h"
#include "experiments/config/learning_config.h"
#include "systems/config/config_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using rcdpr::systems::ConfigError;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rcdpr::systems::ConfigFile file = rcdpr::systems::ConfigFile::Parse(text, "fuzz.yaml");
    // Each reader on its own, so that an error in one section does not hide the others; the
    // domain randomisation's ranges checked against the robot when both were read.
    rcdpr::cdpr::CdprConfig robot;
    bool robot_read = false;
    try {
      robot = rcdpr::cdpr::ReadCdprConfig(file);
      robot_read = true;
    } catch (const ConfigError&) {
    }
    try {
      const rcdpr::experiments::LearningConfig learning = rcdpr::experiments::ReadLearningConfig(file);
      if (robot_read) rcdpr::experiments::FindRandomizationProblem(robot, learning.domain_randomization);
    } catch (const ConfigError&) {
    }
    file.RejectUnreadSections();
  } catch (const ConfigError&) {
  }
  return 0;
}
