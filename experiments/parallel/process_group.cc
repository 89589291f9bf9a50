#include "experiments/parallel/process_group.h"

#include <cstdlib>
#include <memory>
#include <string>

#include "experiments/parallel/mpi_job.h"

namespace rcdpr::experiments {
namespace {

// The number of ranks the launcher started (0: a launcher that does not say), or -1 when no MPI
// launcher started this process.
int LaunchedRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::atoi(value);
  }
  return std::getenv("PMIX_RANK") != nullptr ? 0 : -1;
}

}  // namespace

const ProcessGroup* LaunchedProcessGroup() {
  static const std::unique_ptr<ProcessGroup> group = [] {
    const int ranks = LaunchedRanks();
    return ranks < 0 ? nullptr : internal::JoinMpiJob(ranks);
  }();
  return group.get();
}

}  // namespace rcdpr::experiments
