#include <stdexcept>
#include <string>

#include "experiments/parallel/mpi_job.h"

namespace rcdpr::experiments::internal {

std::unique_ptr<ProcessGroup> JoinMpiJob(int launched_ranks) {
  if (launched_ranks == 1) return nullptr;  // one rank: the same as a process on its own
  throw std::runtime_error(
      "started as one of " + (launched_ranks > 1 ? std::to_string(launched_ranks) : std::string("several")) +
      " MPI ranks, but this build of rcdpr has no MPI (each rank would run the whole experiment): install "
      "libopenmpi-dev and configure again, or run without mpirun");
}

}  // namespace rcdpr::experiments::internal
