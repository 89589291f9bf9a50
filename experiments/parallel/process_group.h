#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// The processes of one distributed run: the ranks of an MPI job (started by mpirun, or srun under
// Slurm), each running the same program with the same arguments and taking its share of the work,
// with rank 0 gathering the results and writing the output. A comparison spreads its references
// over the ranks and a sweep its trainings (ComparisonSpec::ranks, SweepSpec::ranks).
class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int Rank() const = 0;
  virtual int Size() const = 0;
  bool IsRoot() const { return Rank() == 0; }
  // Collective (every rank must call it): every rank's `bytes` on rank 0, in rank order; an empty
  // list on the other ranks.
  virtual std::vector<std::string> GatherToRoot(const std::string& bytes) const = 0;
};

// The MPI job this process was started in, found by the launcher's environment (OpenMPI's mpirun:
// OMPI_COMM_WORLD_SIZE; PMI or PMIx launchers such as srun: PMI_SIZE, PMIX_RANK), with MPI
// initialised at the first call and finalised at exit; nullptr for a process started on its own.
// Call it before the process starts threads. Throws std::runtime_error when the process is one of
// several ranks but this build has no MPI (each rank would run the whole experiment).
const ProcessGroup* LaunchedProcessGroup();

}  // namespace rcdpr::experiments
