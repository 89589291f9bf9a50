#include "experiments/parallel/mpi_job.h"

#include <mpi.h>

#include <climits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcdpr::experiments::internal {
namespace {

void Check(int status, const char* call) {
  if (status == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(status, text, &length);
  throw std::runtime_error(std::string("MPI: ") + call + ": " + std::string(text, length));
}

// MPI_COMM_WORLD of this process, from MPI_Init to MPI_Finalize.
class MpiProcessGroup final : public ProcessGroup {
 public:
  MpiProcessGroup() {
    Check(MPI_Init(nullptr, nullptr), "MPI_Init");
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    Check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    Check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  }
  ~MpiProcessGroup() override { MPI_Finalize(); }
  MpiProcessGroup(const MpiProcessGroup&) = delete;
  MpiProcessGroup& operator=(const MpiProcessGroup&) = delete;

  int Rank() const override { return rank_; }
  int Size() const override { return size_; }

  std::vector<std::string> GatherToRoot(const std::string& bytes) const override {
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
      throw std::runtime_error("MPI: rank " + std::to_string(rank_) + " has more than 2 GiB to send to rank 0");
    }
    const int length = static_cast<int>(bytes.size());
    std::vector<int> lengths(IsRoot() ? size_ : 0), offsets(IsRoot() ? size_ : 0);
    Check(MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    long total = 0;
    for (int r = 0; r < static_cast<int>(lengths.size()); ++r) {
      offsets[r] = static_cast<int>(total);
      total += lengths[r];
    }
    if (total > INT_MAX) throw std::runtime_error("MPI: the ranks have more than 2 GiB to send to rank 0");
    std::string all(static_cast<std::size_t>(total), '\0');
    Check(MPI_Gatherv(bytes.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, 0,
                      MPI_COMM_WORLD),
          "MPI_Gatherv");
    std::vector<std::string> gathered;
    for (int r = 0; r < static_cast<int>(lengths.size()); ++r) gathered.push_back(all.substr(offsets[r], lengths[r]));
    return gathered;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace

std::unique_ptr<ProcessGroup> JoinMpiJob(int) { return std::make_unique<MpiProcessGroup>(); }

}  // namespace rcdpr::experiments::internal
