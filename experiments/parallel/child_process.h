#pragma once

#include <sys/types.h>

namespace rcdpr::experiments {

// The first call in a child process just forked from `parent` (RunJobsInProcesses' jobs,
// RunInWorkerProcesses' workers): the kernel sends the child SIGKILL when the parent ends, however
// it ends (kill -9 included; Linux's PR_SET_PDEATHSIG), and the child ends at once if the parent
// ended between the fork and this call. Outputs are written atomically, so a killed child leaves
// none half written. The fork must happen on the thread that lives as long as the parent's work
// (the signal follows the forking thread): the callers fork from the calling thread and wait there.
void EndWithParent(pid_t parent);

}  // namespace rcdpr::experiments
