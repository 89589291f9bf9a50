#include "experiments/training/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "experiments/parallel/job_processes.h"
#include "experiments/training/sweep_eta.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Sweep, PlansEverySeedInTrainingOrderWithTheSliderFirst) {
  SweepSpec spec;
  spec.trainings = {"tension-slider", "tau", "slider"};
  spec.seeds = {4, 7};
  spec.out_dir = "/sweep";
  const std::vector<SweepJob> jobs = PlanSweep(spec);
  ASSERT_EQ(jobs.size(), 6u);
  EXPECT_EQ(jobs[0].training.name, "tau");
  EXPECT_EQ(jobs[1].training.name, "slider");
  EXPECT_EQ(jobs[2].training.name, "tension-slider");
  EXPECT_EQ(jobs[2].after, (std::vector<int>{1}));
  EXPECT_EQ(jobs[5].after, (std::vector<int>{4}));
  EXPECT_EQ(jobs[4].seed, 7u);
  EXPECT_EQ(jobs[4].directory, "/sweep/seed-7/slider");
}

// A seed named twice is planned once (two runs on one folder would refuse each other).
TEST(Sweep, PlansASeedNamedTwiceOnce) {
  SweepSpec spec;
  spec.trainings = {"tau", "tau"};
  spec.seeds = {3, 0, 3, 0};
  spec.out_dir = "/sweep";
  const std::vector<SweepJob> jobs = PlanSweep(spec);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].seed, 3u);
  EXPECT_EQ(jobs[1].seed, 0u);
}

TEST(Sweep, RejectsWhatItCannotTrain) {
  SweepSpec spec;
  spec.seeds = {0};
  spec.out_dir = ::testing::TempDir() + "no_sweep";
  std::filesystem::remove_all(spec.out_dir);
  spec.trainings = {"tau", "pi3"};
  EXPECT_THAT([&] { PlanSweep(spec); }, ThrowsMessage<std::invalid_argument>(HasSubstr(
                                            "no training 'pi3' (known: tau, end-to-end, slider, tension-priors, "
                                            "tension-slider)")));
  spec.trainings = {"tension-slider"};
  EXPECT_THAT([&] { PlanSweep(spec); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("tension-slider trains on the seed's slider agent")));
  // A slider agent the tree already holds will do.
  std::filesystem::create_directories(spec.out_dir + "/seed-0/slider");
  std::ofstream(spec.out_dir + "/seed-0/slider/training.txt") << "done";
  EXPECT_EQ(PlanSweep(spec).size(), 1u);
  spec.seeds.clear();
  EXPECT_THROW(PlanSweep(spec), std::invalid_argument);
}

TEST(SweepEta, IsTheRemainingJobsAtTheirTrainingsMeanDurationOverTheWorkers) {
  const std::map<std::string, std::vector<double>> durations = {{"tau", {50.0, 70.0}}, {"slider", {300.0}}};
  // (60 + 60 + 300) s over two workers.
  EXPECT_EQ(DescribeSweepEta({"tau", "slider", "tau"}, durations, 2, "the sweep"), ", ETA of the sweep 210 s");
  EXPECT_EQ(DescribeSweepEta({"slider"}, durations, 1, "the rank's jobs"), ", ETA of the rank's jobs 300 s");
  EXPECT_EQ(DescribeSweepEta({}, durations, 2, "the sweep"), ", ETA of the sweep 0 s");
}

TEST(SweepEta, NamesTheTrainingsNoneOfWhoseJobsHasEnded) {
  const std::map<std::string, std::vector<double>> durations = {{"tau", {40.0}}};
  // The case: a fast training's mean is no estimate of the slow ones.
  EXPECT_EQ(DescribeSweepEta({"end-to-end", "tau", "tension-slider", "end-to-end"}, durations, 2, "the sweep"),
            ", ETA of the sweep 20 s + the end-to-end, tension-slider jobs (none ended yet)");
  EXPECT_EQ(DescribeSweepEta({"end-to-end", "slider"}, durations, 2, "the sweep"),
            ", ETA of the sweep unknown (no end-to-end, slider job has ended yet)");
  // Before the first job ends, no ETA at all.
  EXPECT_EQ(DescribeSweepEta({"tau", "end-to-end"}, {}, 2, "the sweep"), "");
}

// D7: kill -9 of the process running the jobs (rcdpr sweep) ends its job processes too. This
// test process becomes the subreaper of the orphans, so that it can see how the job ended.
TEST(JobProcesses, AJobEndsWhenItsParentIsKilled) {
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    ::close(fds[0]);
    RunJobsInProcesses(
        1, 1, {{}},
        [&](int) {
          const pid_t self = ::getpid();
          if (::write(fds[1], &self, sizeof(self)) != sizeof(self)) return 1;
          ::sleep(60);  // a long training
          return 0;
        },
        [](int, bool, double) {});
    _exit(0);
  }
  ::close(fds[1]);
  pid_t job = 0;
  ASSERT_EQ(::read(fds[0], &job, sizeof(job)), static_cast<ssize_t>(sizeof(job)));
  ::close(fds[0]);
  ::kill(parent, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(parent, &status, 0), parent);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  pid_t reaped = 0;
  while (reaped == 0 && std::chrono::steady_clock::now() < deadline) {
    reaped = ::waitpid(job, &status, WNOHANG);
    if (reaped == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (reaped == 0) ::kill(job, SIGKILL);  // do not leave it behind when the test fails
  ASSERT_EQ(reaped, job) << "the job outlived its killed parent";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
}

TEST(JobProcesses, RunsJobsAfterWhatTheyNeedAndSkipsThoseWhoseNeedsFailed) {
  // Job 1 fails; job 2 needs it and does not run; job 3 needs job 0 and runs after it.
  const std::string marks = ::testing::TempDir() + "job_marks";
  std::filesystem::remove_all(marks);
  std::filesystem::create_directories(marks);
  std::vector<std::pair<int, bool>> ended;
  const int failed = RunJobsInProcesses(
      4, 2, {{}, {}, {1}, {0}},
      [&](int job) {
        std::ofstream(marks + "/" + std::to_string(job)) << "ran";
        return job == 1 ? 3 : 0;
      },
      [&](int job, bool succeeded, double) { ended.emplace_back(job, succeeded); });
  EXPECT_EQ(failed, 2);
  ASSERT_EQ(ended.size(), 4u);
  EXPECT_TRUE(std::filesystem::exists(marks + "/0"));
  EXPECT_TRUE(std::filesystem::exists(marks + "/3"));
  EXPECT_FALSE(std::filesystem::exists(marks + "/2"));
  const auto position = [&](int job) {
    for (std::size_t i = 0; i < ended.size(); ++i) {
      if (ended[i].first == job) return static_cast<int>(i);
    }
    return -1;
  };
  EXPECT_LT(position(0), position(3));
  EXPECT_LT(position(1), position(2));
  EXPECT_FALSE(ended[position(2)].second);
  // A job that throws fails without taking the parent down.
  EXPECT_EQ(RunJobsInProcesses(
                1, 1, {{}}, [](int) -> int { throw std::runtime_error("no"); }, [](int, bool, double) {}),
            1);
}

}  // namespace
}  // namespace rcdpr::experiments
