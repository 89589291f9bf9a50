#include "experiments/parallel/job_processes.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

#include "experiments/parallel/child_process.h"

namespace rcdpr::experiments {
namespace {

[[noreturn]] void RunChild(int job, const std::function<int(int)>& run) {
  int status = 1;
  try {
    status = run(job);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "job %d: error: %s\n", job, e.what());
  } catch (...) {
    std::fprintf(stderr, "job %d: unknown error\n", job);
  }
  std::fflush(nullptr);
  _exit(status);
}

}  // namespace

JobReadiness Readiness(const std::vector<int>& after, const std::vector<JobState>& state) {
  bool ready = true;
  for (int d : after) {
    if (state[d] == JobState::kFailed) return JobReadiness::kDoomed;
    ready = ready && state[d] == JobState::kSucceeded;
  }
  return ready ? JobReadiness::kReady : JobReadiness::kWaiting;
}

int RunJobsInProcesses(int count, int parallel, const std::vector<std::vector<int>>& after,
                       const std::function<int(int job)>& run,
                       const std::function<void(int job, bool succeeded, double seconds)>& done) {
  if (parallel < 1) throw std::invalid_argument("RunJobsInProcesses: at least one process at a time");
  if (static_cast<int>(after.size()) != count) {
    throw std::invalid_argument("RunJobsInProcesses: one dependency list per job");
  }
  std::vector<JobState> state(count, JobState::kWaiting);
  std::map<pid_t, std::pair<int, std::chrono::steady_clock::time_point>> running;
  int failed = 0;
  std::fflush(nullptr);
  while (true) {
    // Jobs whose dependency failed fail too; ready jobs start while there is room.
    bool changed = true;
    while (changed) {
      changed = false;
      for (int j = 0; j < count; ++j) {
        if (state[j] != JobState::kWaiting) continue;
        const JobReadiness readiness = Readiness(after[j], state);
        if (readiness == JobReadiness::kDoomed) {
          state[j] = JobState::kFailed;
          ++failed;
          done(j, false, 0.0);
          changed = true;
        } else if (readiness == JobReadiness::kReady && static_cast<int>(running.size()) < parallel) {
          std::fflush(nullptr);  // else the child would write the parent's buffered output again
          const pid_t parent = ::getpid();
          const pid_t pid = ::fork();
          if (pid < 0) throw std::runtime_error(std::string("RunJobsInProcesses: fork: ") + std::strerror(errno));
          if (pid == 0) {
            EndWithParent(parent);
            RunChild(j, run);
          }
          state[j] = JobState::kRunning;
          running[pid] = {j, std::chrono::steady_clock::now()};
          changed = true;
        }
      }
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("RunJobsInProcesses: waitpid: ") + std::strerror(errno));
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const auto [job, start] = found->second;
    running.erase(found);
    const bool succeeded = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    state[job] = succeeded ? JobState::kSucceeded : JobState::kFailed;
    if (!succeeded) ++failed;
    done(job, succeeded, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  for (int j = 0; j < count; ++j) {
    if (state[j] != JobState::kWaiting) continue;  // a dependency cycle
    ++failed;
    done(j, false, 0.0);
  }
  return failed;
}

}  // namespace rcdpr::experiments
