#include "systems/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rcdpr::systems {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

// Flushes the directory that holds `path`, so that a rename into it survives a crash. A failure
// leaves a complete file behind, so it is not an error.
void SyncDirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void Rename(const std::string& temporary_path, const std::string& path, const std::string& caller) {
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary_path.c_str());
    throw std::runtime_error(caller + ": renaming '" + temporary_path + "' to '" + path + "' failed (" + reason + ")");
  }
  SyncDirectoryOf(path);
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

void WriteFileAtomically(const std::string& path, std::string_view contents, const std::string& caller) {
  const std::string temporary = TemporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(caller + ": cannot open '" + temporary + "' for writing (" + ErrnoText() + ")");
  const auto fail = [&](const std::string& what) {
    const std::string reason = ErrnoText();
    ::close(fd);
    ::unlink(temporary.c_str());
    throw std::runtime_error(caller + ": " + what + " '" + temporary + "' failed (" + reason + ")");
  };
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("writing");
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync of");
  if (::close(fd) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary.c_str());
    throw std::runtime_error(caller + ": closing '" + temporary + "' failed (" + reason + ")");
  }
  Rename(temporary, path, caller);
}

void ReplaceAtomically(const std::string& temporary_path, const std::string& path, const std::string& caller) {
  const int fd = ::open(temporary_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error(caller + ": cannot open '" + temporary_path + "' to move it to '" + path + "' (" +
                             ErrnoText() + ")");
  }
  const bool synced = ::fsync(fd) == 0;
  const std::string reason = ErrnoText();
  ::close(fd);
  if (!synced) {
    ::unlink(temporary_path.c_str());
    throw std::runtime_error(caller + ": fsync of '" + temporary_path + "' failed (" + reason + ")");
  }
  Rename(temporary_path, path, caller);
}

}  // namespace rcdpr::systems
