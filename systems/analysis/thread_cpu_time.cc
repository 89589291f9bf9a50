#include "systems/analysis/thread_cpu_time.h"

#include <time.h>

namespace rcdpr::systems {

double ThreadCpuTime() {
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace rcdpr::systems
