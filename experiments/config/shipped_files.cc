#include "experiments/config/shipped_files.h"

#include <cstdlib>
#include <filesystem>

namespace rcdpr::experiments {

std::string ShippedPath(const std::string& relative) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (const char* data = std::getenv("RCDPR_DATA_DIR"); data != nullptr && *data != '\0') {
    return (fs::path(data) / relative).string();
  }
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path beside = executable.parent_path().parent_path() / "share" / "rcdpr" / relative;
    if (fs::exists(beside, error)) return beside.string();
  }
  const fs::path installed = fs::path(RCDPR_INSTALL_DATA_DIR) / relative;
  if (fs::exists(installed, error)) return installed.string();
  return (fs::path(RCDPR_SOURCE_DIR) / "examples" / relative).string();
}

}  // namespace rcdpr::experiments
