#include "experiments/parallel/worker_processes.h"

#include <gtest/gtest.h>

#include <csignal>
#include <map>

namespace rcdpr::experiments {
namespace {

TEST(WorkerProcesses, DeliversEveryRecordOfEveryWorker) {
  std::map<int, std::vector<std::string>> received;
  RunInWorkerProcesses(
      3,
      [](int worker, const EmitRecord& emit) {
        // Large records too: more than a pipe holds, so that the parent must read while they write.
        for (int i = 0; i < 40; ++i) emit(std::to_string(worker) + ":" + std::to_string(i) + std::string(5000, 'x'));
      },
      [&](int worker, const std::string& record) { received[worker].push_back(record.substr(0, record.find('x'))); });
  ASSERT_EQ(received.size(), 3u);
  for (int w = 0; w < 3; ++w) {
    ASSERT_EQ(received[w].size(), 40u);
    for (int i = 0; i < 40; ++i) EXPECT_EQ(received[w][i], std::to_string(w) + ":" + std::to_string(i));
  }
}

TEST(WorkerProcesses, RethrowsAWorkersExceptionWithItsMessage) {
  int records = 0;
  try {
    RunInWorkerProcesses(
        2,
        [](int worker, const EmitRecord& emit) {
          emit("first");
          if (worker == 1) throw std::invalid_argument("pi3, reference 7: no such policy");
        },
        [&](int, const std::string&) { ++records; });
    FAIL() << "expected the worker's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "pi3, reference 7: no such policy");
  }
  EXPECT_EQ(records, 2);
}

TEST(WorkerProcesses, ReportsAWorkerKilledByASignal) {
  try {
    RunInWorkerProcesses(
        1, [](int, const EmitRecord&) { std::raise(SIGKILL); }, [](int, const std::string&) {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("worker 0 was killed by signal 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rcdpr::experiments
