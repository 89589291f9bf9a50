#pragma once

#include <functional>
#include <string>

#include "experiments/parallel/process_group.h"
#include "experiments/parallel/worker_processes.h"

namespace rcdpr::experiments {

// RunInWorkerProcesses on the ranks of a ProcessGroup: each rank is one worker, running
// work(rank, emit) in its own process (no fork); then every rank's records go to rank 0, which hands
// them to receive(rank, record) in rank order. Collective. An exception in a rank's work is held
// until the records are gathered (so that no rank waits for ever) and then rethrown as
// std::runtime_error on that rank and on rank 0, naming the rank.
void RunWorkOnRanks(const ProcessGroup& group, const std::function<void(int worker, const EmitRecord& emit)>& work,
                    const std::function<void(int worker, const std::string& record)>& receive);

}  // namespace rcdpr::experiments
