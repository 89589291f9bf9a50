#pragma once

namespace rcdpr::systems {

// CPU time of the calling thread in seconds (CLOCK_THREAD_CPUTIME_ID): what a block's update or a
// solve costs, unaffected by other threads and processes.
double ThreadCpuTime();

}  // namespace rcdpr::systems
