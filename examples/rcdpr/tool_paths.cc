#include "examples/rcdpr/tool_paths.h"

#include <filesystem>

namespace rcdpr::tool {

std::string ShippedPath(const std::string& relative) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = executable.parent_path().parent_path() / "share" / "rcdpr" / relative;
    if (std::filesystem::exists(installed)) return installed.string();
  }
  return (std::filesystem::path(RCDPR_SOURCE_DIR) / "examples" / relative).string();
}

}  // namespace rcdpr::tool
