#pragma once

#include <functional>
#include <string>

namespace rcdpr::experiments {

// Sends one record (any bytes) from a worker process to the parent.
using EmitRecord = std::function<void(const std::string& record)>;

// Runs work(worker, emit) for worker = 0 .. workers-1, each in its own forked process, and hands
// every record a worker emits to receive(worker, record) in the parent as it arrives. For work
// that must not share a process: Debian's sequential MUMPS (Ipopt's linear solver) keeps
// process-wide state, so Ipopt solves run in parallel only in separate processes. Returns when
// every worker has ended; an exception in a worker is rethrown in the parent as
// std::runtime_error with its message, a worker that dies otherwise is reported with its exit
// status or signal. Call it before the process starts threads (fork copies only the caller's).
void RunInWorkerProcesses(int workers, const std::function<void(int worker, const EmitRecord& emit)>& work,
                          const std::function<void(int worker, const std::string& record)>& receive);

}  // namespace rcdpr::experiments
