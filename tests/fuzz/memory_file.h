#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rcdpr::fuzz {

// Bytes as a file that the loaders open by path, without touching a disk: an anonymous memory
// file (memfd), reached as /proc/self/fd/N. Aborts (a harness failure, not a finding) when the
// kernel refuses it.
class MemoryFile {
 public:
  explicit MemoryFile(const std::string& bytes) : fd_(::memfd_create("rcdpr_fuzz", MFD_CLOEXEC)) {
    if (fd_ < 0) Abort("memfd_create");
    size_t written = 0;
    while (written < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
      if (n <= 0) Abort("write");
      written += static_cast<size_t>(n);
    }
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  ~MemoryFile() { ::close(fd_); }

  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  [[noreturn]] static void Abort(const char* what) {
    std::perror(what);
    std::abort();
  }

  int fd_;
};

}  // namespace rcdpr::fuzz
