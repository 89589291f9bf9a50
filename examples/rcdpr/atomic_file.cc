#include "examples/rcdpr/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace rcdpr::tool {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    file << contents;
    file.close();
    if (!file) {
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": writing failed (" + std::strerror(errno) + ")");
    }
  }
  ReplaceAtomically(temporary, path);
}

void ReplaceAtomically(const std::string& temporary_path, const std::string& path) {
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary_path.c_str());
    throw std::runtime_error(path + ": cannot replace the file (" + reason + ")");
  }
}

}  // namespace rcdpr::tool
