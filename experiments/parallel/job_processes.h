#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rcdpr::experiments {

// A job of RunJobsInProcesses or RunJobsOnRanks (rank_jobs.h).
enum class JobState { kWaiting, kRunning, kSucceeded, kFailed };
// What a waiting job may do: start (every job it waits for succeeded), fail without running (one
// of them failed), or wait.
enum class JobReadiness { kReady, kDoomed, kWaiting };
JobReadiness Readiness(const std::vector<int>& after, const std::vector<JobState>& state);

// Runs jobs 0 .. count-1, each in its own forked process, at most `parallel` at a time, a job
// only once every job it depends on (`after[j]`) has succeeded; `run(j)` is the job (its return
// value is the process's exit status, an exception exits 1 after printing its message to
// stderr). `done(j, succeeded, seconds)` is called in the parent as each job ends. A job whose
// dependency failed is not run (reported as failed). Call it before the process starts threads.
// Returns the number of jobs that failed or were not run.
int RunJobsInProcesses(int count, int parallel, const std::vector<std::vector<int>>& after,
                       const std::function<int(int job)>& run,
                       const std::function<void(int job, bool succeeded, double seconds)>& done);

}  // namespace rcdpr::experiments
