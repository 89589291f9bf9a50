#pragma once

#include <functional>
#include <vector>

#include "experiments/parallel/process_group.h"

namespace rcdpr::experiments {

// Which rank of `ranks` runs each job: jobs joined by dependencies (`after[j]`, the jobs j waits
// for) form a group that one rank runs; the groups, in the order of their first job, are dealt
// round robin to ranks 0, 1, ...
std::vector<int> RanksOfJobs(const std::vector<std::vector<int>>& after, int ranks);

// RunJobsInProcesses on the ranks of a ProcessGroup: each rank runs the jobs RanksOfJobs gives it,
// one at a time in its own process (no fork), a job only after the jobs it waits for, calling
// done(j, succeeded, seconds) as each ends (on that rank). `run(j)` returns the job's status (0:
// succeeded); an exception fails the job, its message printed to stderr. Collective. Returns, on
// rank 0, the number of jobs of all ranks that failed or were not run (once every rank has ended),
// on the other ranks that number of their own.
int RunJobsOnRanks(const ProcessGroup& group, const std::vector<std::vector<int>>& after,
                   const std::function<int(int job)>& run,
                   const std::function<void(int job, bool succeeded, double seconds)>& done);

}  // namespace rcdpr::experiments
