// RunWorkOnRanks and RunJobsOnRanks against a scripted group: this process is one rank, and what
// the other ranks send to rank 0 is given (the real MPI runs are the mpirun tests of tests/tool).
#include "experiments/parallel/rank_work.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "experiments/parallel/rank_jobs.h"

namespace rcdpr::experiments {
namespace {

using ::testing::ElementsAre;
using ::testing::Pair;
using ::testing::ThrowsMessage;

// Rank `rank` of `size`; as rank 0 it "gathers" its own bytes and `others` (ranks 1, 2, ...).
class ScriptedGroup final : public ProcessGroup {
 public:
  ScriptedGroup(int rank, int size, std::vector<std::string> others = {})
      : rank_(rank), size_(size), others_(std::move(others)) {}
  int Rank() const override { return rank_; }
  int Size() const override { return size_; }
  std::vector<std::string> GatherToRoot(const std::string& bytes) const override {
    sent_.push_back(bytes);
    if (rank_ != 0) return {};
    std::vector<std::string> all = {bytes};
    all.insert(all.end(), others_.begin(), others_.end());
    return all;
  }
  const std::vector<std::string>& sent() const { return sent_; }

 private:
  int rank_, size_;
  std::vector<std::string> others_;
  mutable std::vector<std::string> sent_;
};

// What a rank sends after emitting `records` (and failing with `error`, when given).
std::string Message(const std::vector<std::string>& records, const std::string& error = "") {
  std::vector<std::pair<int, std::string>> received;
  ScriptedGroup rank1(1, 2);
  try {
    RunWorkOnRanks(
        rank1,
        [&](int, const EmitRecord& emit) {
          for (const std::string& record : records) emit(record);
          if (!error.empty()) throw std::runtime_error(error);
        },
        [](int, const std::string&) {});
  } catch (const std::runtime_error&) {
  }
  return rank1.sent().at(0);
}

TEST(RankWork, RankZeroReceivesEveryRanksRecordsInRankOrder) {
  ScriptedGroup root(0, 3, {Message({"b1", ""}), Message({"c1"})});
  std::vector<std::pair<int, std::string>> received;
  RunWorkOnRanks(
      root,
      [](int rank, const EmitRecord& emit) {
        EXPECT_EQ(rank, 0);
        emit("a1");
        emit(std::string("a\0b", 3));
      },
      [&](int rank, const std::string& record) { received.emplace_back(rank, record); });
  EXPECT_THAT(received,
              ElementsAre(Pair(0, "a1"), Pair(0, std::string("a\0b", 3)), Pair(1, "b1"), Pair(1, ""), Pair(2, "c1")));
}

TEST(RankWork, AFailingRankStillTakesPartAndRankZeroNamesIt) {
  ScriptedGroup root(0, 3, {Message({"b1"}), Message({"c1"}, "reference 7 diverged")});
  std::vector<std::string> received;
  EXPECT_THAT(
      [&] {
        RunWorkOnRanks(
            root, [](int, const EmitRecord& emit) { emit("a1"); },
            [&](int, const std::string& record) { received.push_back(record); });
      },
      ThrowsMessage<std::runtime_error>("rank 2: reference 7 diverged"));
  EXPECT_THAT(received, ElementsAre("a1", "b1", "c1"));  // what came before the failure
  // The failing rank sent its message (the collective completed) and throws too.
  ScriptedGroup rank1(1, 2);
  EXPECT_THAT(
      [&] {
        RunWorkOnRanks(
            rank1, [](int, const EmitRecord&) { throw std::runtime_error("no"); }, [](int, const std::string&) {});
      },
      ThrowsMessage<std::runtime_error>("rank 1: no"));
  EXPECT_EQ(rank1.sent().size(), 1u);
}

TEST(RankWork, ACutMessageIsAnError) {
  std::string cut = Message({"record"});
  cut.pop_back();
  ScriptedGroup root(0, 2, {cut});
  EXPECT_THAT(
      [&] {
        RunWorkOnRanks(
            root, [](int, const EmitRecord&) {}, [](int, const std::string&) {});
      },
      ThrowsMessage<std::runtime_error>("rank 1 sent a cut frame"));
}

TEST(RankJobs, DependentJobsShareARankAndGroupsGoRoundRobin) {
  // Jobs 1 -> 2 and 0 -> 4 -> 5 are groups; 3 alone.
  const std::vector<std::vector<int>> after = {{}, {}, {1}, {}, {0}, {4}};
  EXPECT_EQ(RanksOfJobs(after, 2), (std::vector<int>{0, 1, 1, 0, 0, 0}));
  EXPECT_EQ(RanksOfJobs(after, 3), (std::vector<int>{0, 1, 1, 2, 0, 0}));
  EXPECT_EQ(RanksOfJobs(after, 1), (std::vector<int>(6, 0)));
  EXPECT_THROW(RanksOfJobs({{3}}, 2), std::invalid_argument);
  EXPECT_THROW(RanksOfJobs(after, 0), std::invalid_argument);
}

TEST(RankJobs, EachRankRunsItsOwnJobsAndRankZeroCountsEveryFailure) {
  const std::vector<std::vector<int>> after = {{}, {}, {1}, {}};  // ranks 0, 1, 1, 0 of 2
  const auto count = [](int failed) { return std::string(reinterpret_cast<const char*>(&failed), sizeof(failed)); };
  std::vector<std::pair<int, bool>> ended;
  const auto done = [&](int job, bool succeeded, double) { ended.emplace_back(job, succeeded); };
  ScriptedGroup root(0, 2, {count(2)});
  EXPECT_EQ(RunJobsOnRanks(
                root, after, [](int job) { return job == 3 ? 1 : 0; }, done),
            3);
  EXPECT_THAT(ended, ElementsAre(Pair(0, true), Pair(3, false)));
  // Rank 1: job 1 throws, so job 2, which waits for it, fails without running.
  ended.clear();
  std::vector<int> ran;
  ScriptedGroup rank1(1, 2);
  const int failed = RunJobsOnRanks(
      rank1, after,
      [&](int job) -> int {
        ran.push_back(job);
        throw std::runtime_error("out of memory");
      },
      done);
  EXPECT_EQ(failed, 2);
  EXPECT_EQ(ran, (std::vector<int>{1}));
  EXPECT_THAT(ended, ElementsAre(Pair(1, false), Pair(2, false)));
  EXPECT_EQ(rank1.sent().at(0), count(2));
}

}  // namespace
}  // namespace rcdpr::experiments
