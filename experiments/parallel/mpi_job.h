#pragma once

#include <memory>

#include "experiments/parallel/process_group.h"

namespace rcdpr::experiments::internal {

// Joins the MPI job that launched this process (MPI_Init; MPI_Finalize when the group is
// destroyed). `launched_ranks` is the launcher's count, 0 when it does not say. Implemented by
// mpi_job.cc in a build with MPI and by mpi_job_unavailable.cc without it.
std::unique_ptr<ProcessGroup> JoinMpiJob(int launched_ranks);

}  // namespace rcdpr::experiments::internal
