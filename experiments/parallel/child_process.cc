#include "experiments/parallel/child_process.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>

namespace rcdpr::experiments {

void EndWithParent(pid_t parent) {
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) _exit(1);
}

}  // namespace rcdpr::experiments
