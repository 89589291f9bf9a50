#include "experiments/parallel/rank_jobs.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "experiments/parallel/job_processes.h"

namespace rcdpr::experiments {
namespace {

int Root(std::vector<int>* parent, int j) {
  while ((*parent)[j] != j) j = (*parent)[j] = (*parent)[(*parent)[j]];
  return j;
}

}  // namespace

std::vector<int> RanksOfJobs(const std::vector<std::vector<int>>& after, int ranks) {
  if (ranks < 1) throw std::invalid_argument("RanksOfJobs: at least one rank");
  const int count = static_cast<int>(after.size());
  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  for (int j = 0; j < count; ++j) {
    for (int d : after[j]) {
      if (d < 0 || d >= count)
        throw std::invalid_argument("RanksOfJobs: job " + std::to_string(j) + " waits for no job " + std::to_string(d));
      parent[Root(&parent, d)] = Root(&parent, j);
    }
  }
  std::vector<int> rank_of_group(count, -1), rank(count);
  int groups = 0;
  for (int j = 0; j < count; ++j) {
    int& group_rank = rank_of_group[Root(&parent, j)];
    if (group_rank < 0) group_rank = groups++ % ranks;
    rank[j] = group_rank;
  }
  return rank;
}

int RunJobsOnRanks(const ProcessGroup& group, const std::vector<std::vector<int>>& after,
                   const std::function<int(int job)>& run,
                   const std::function<void(int job, bool succeeded, double seconds)>& done) {
  const std::vector<int> rank = RanksOfJobs(after, group.Size());
  const int count = static_cast<int>(after.size());
  std::vector<JobState> state(count, JobState::kWaiting);
  int failed = 0;
  for (bool progress = true; progress;) {
    progress = false;
    for (int j = 0; j < count; ++j) {
      if (rank[j] != group.Rank() || state[j] != JobState::kWaiting) continue;
      const JobReadiness readiness = Readiness(after[j], state);
      if (readiness == JobReadiness::kWaiting) continue;
      progress = true;
      if (readiness == JobReadiness::kDoomed) {
        state[j] = JobState::kFailed;
        ++failed;
        done(j, false, 0.0);
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      int status = 1;
      try {
        status = run(j);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "job %d: error: %s\n", j, e.what());
      }
      state[j] = status == 0 ? JobState::kSucceeded : JobState::kFailed;
      if (status != 0) ++failed;
      done(j, status == 0, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  for (int j = 0; j < count; ++j) {
    if (rank[j] != group.Rank() || state[j] != JobState::kWaiting) continue;  // a dependency cycle
    ++failed;
    done(j, false, 0.0);
  }
  const std::vector<std::string> counts =
      group.GatherToRoot(std::string(reinterpret_cast<const char*>(&failed), sizeof(failed)));
  if (!group.IsRoot()) return failed;
  int total = 0;
  for (const std::string& bytes : counts) {
    int one = 0;
    if (bytes.size() != sizeof(one)) throw std::runtime_error("RunJobsOnRanks: a rank sent a malformed count");
    std::memcpy(&one, bytes.data(), sizeof(one));
    total += one;
  }
  return total;
}

}  // namespace rcdpr::experiments
