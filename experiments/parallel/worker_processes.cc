#include "experiments/parallel/worker_processes.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "experiments/parallel/child_process.h"

namespace rcdpr::experiments {
namespace {

// Frames on the pipe: kind (1 byte: record or error), length (4 bytes), the bytes.
enum FrameKind : char { kRecord = 'R', kError = 'E' };

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

void WriteFrame(int fd, FrameKind kind, const std::string& bytes) {
  const auto length = static_cast<std::uint32_t>(bytes.size());
  char header[5];
  header[0] = kind;
  std::memcpy(header + 1, &length, sizeof(length));
  if (!WriteAll(fd, header, sizeof(header)) || !WriteAll(fd, bytes.data(), bytes.size())) _exit(3);
}

[[noreturn]] void RunWorker(int worker, int fd, const std::function<void(int, const EmitRecord&)>& work) {
  int status = 0;
  try {
    work(worker, [fd](const std::string& record) { WriteFrame(fd, kRecord, record); });
  } catch (const std::exception& e) {
    WriteFrame(fd, kError, e.what());
    status = 1;
  } catch (...) {
    WriteFrame(fd, kError, "unknown exception");
    status = 1;
  }
  ::close(fd);
  _exit(status);  // no static destructors or atexit handlers of the parent's copy
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
  std::string error;
};

// Hands the complete frames at the front of `worker.buffer` over and keeps the rest.
void DrainFrames(int index, Worker* worker, const std::function<void(int, const std::string&)>& receive) {
  std::size_t at = 0;
  while (worker->buffer.size() - at >= 5) {
    std::uint32_t length;
    std::memcpy(&length, worker->buffer.data() + at + 1, sizeof(length));
    if (worker->buffer.size() - at - 5 < length) break;
    const std::string bytes = worker->buffer.substr(at + 5, length);
    if (worker->buffer[at] == kError) {
      if (worker->error.empty()) worker->error = bytes;
    } else {
      receive(index, bytes);
    }
    at += 5 + length;
  }
  worker->buffer.erase(0, at);
}

}  // namespace

void RunInWorkerProcesses(int workers, const std::function<void(int worker, const EmitRecord& emit)>& work,
                          const std::function<void(int worker, const std::string& record)>& receive) {
  if (workers < 1) throw std::invalid_argument("RunInWorkerProcesses: at least one worker");
  std::fflush(nullptr);  // buffered output would otherwise be written once per process
  std::vector<Worker> pool(workers);
  for (int w = 0; w < workers; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("worker processes: pipe: ") + std::strerror(errno));
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("worker processes: fork: ") + std::strerror(errno));
    if (pid == 0) {
      EndWithParent(parent);
      ::close(fds[0]);
      for (int v = 0; v < w; ++v) ::close(pool[v].fd);
      RunWorker(w, fds[1], work);
    }
    ::close(fds[1]);
    pool[w].pid = pid;
    pool[w].fd = fds[0];
  }
  std::string receive_error;
  int open = workers;
  std::vector<char> chunk(1 << 16);
  while (open > 0) {
    std::vector<pollfd> waiting;
    std::vector<int> index;
    for (int w = 0; w < workers; ++w) {
      if (pool[w].fd < 0) continue;
      waiting.push_back({pool[w].fd, POLLIN, 0});
      index.push_back(w);
    }
    if (::poll(waiting.data(), waiting.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("worker processes: poll: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < waiting.size(); ++i) {
      if (waiting[i].revents == 0) continue;
      Worker& worker = pool[index[i]];
      const ssize_t got = ::read(worker.fd, chunk.data(), chunk.size());
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        worker.buffer.append(chunk.data(), static_cast<std::size_t>(got));
        try {
          DrainFrames(index[i], &worker, receive);
        } catch (const std::exception& e) {
          if (receive_error.empty()) receive_error = e.what();
        }
        continue;
      }
      ::close(worker.fd);
      worker.fd = -1;
      --open;
    }
  }
  std::string failure;
  for (int w = 0; w < workers; ++w) {
    int status = 0;
    while (::waitpid(pool[w].pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string problem = pool[w].error;
    if (problem.empty() && WIFSIGNALED(status)) {
      problem = "worker " + std::to_string(w) + " was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                strsignal(WTERMSIG(status)) + ")";
    } else if (problem.empty() && WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      problem = "worker " + std::to_string(w) + " exited with status " + std::to_string(WEXITSTATUS(status));
    } else if (problem.empty() && !pool[w].buffer.empty()) {
      problem = "worker " + std::to_string(w) + " ended in the middle of a record";
    }
    if (failure.empty()) failure = problem;
  }
  if (failure.empty()) failure = receive_error;
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace rcdpr::experiments
