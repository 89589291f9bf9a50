#include "experiments/training/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "experiments/parallel/job_processes.h"
#include "experiments/parallel/rank_jobs.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/text_format.h"
#include "experiments/training/agent_training.h"
#include "experiments/training/sweep_eta.h"
#include "experiments/training/sweep_figure.h"
#include "systems/io/atomic_file.h"

namespace rcdpr::experiments {
namespace {

namespace fs = std::filesystem;

std::string SeedFolder(std::uint64_t seed) { return "seed-" + std::to_string(seed); }

AgentTrainingSpec TrainingSpec(const SweepJob& job, const SweepSpec& spec) {
  AgentTrainingSpec training;
  training.agent = job.training.agent;
  if (job.training.on_slider_agent) {
    training.slider_policy = (fs::path(spec.out_dir) / SeedFolder(job.seed) / "slider" / "best.policy").string();
  }
  training.seed = job.seed;
  training.episodes = spec.episodes;
  training.out_dir = job.directory;
  training.config_path = spec.config_path;
  // The rcdpr train command that trains the same actor (training is deterministic for a seed).
  training.command = "rcdpr train --agent " + cdpr::AgentName(job.training.agent) +
                     (training.slider_policy.empty() ? "" : " --slider-policy " + training.slider_policy) +
                     " --config " + spec.config_path + " --seed " + std::to_string(job.seed) +
                     (spec.episodes ? " --episodes " + std::to_string(*spec.episodes) : "") + " --out " +
                     job.directory + " (rcdpr sweep: " + job.training.name + ")";
  const fs::path checkpoint = fs::path(job.directory) / "checkpoint.ckpt";
  if (fs::exists(checkpoint)) {
    training.resume = checkpoint.string();
  } else {
    // The job's own folder, interrupted before its first checkpoint: what it holds (a best.policy of
    // an early evaluation) is what the fresh run writes again.
    training.overwrite = true;
  }
  return training;
}

bool Finished(const SweepJob& job) { return fs::exists(fs::path(job.directory) / "training.txt"); }

std::string ReadBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

const std::vector<SweepTraining>& SweepTrainings() {
  using cdpr::Agent;
  static const std::vector<SweepTraining> trainings = {{"tau", Agent::kTau, false},
                                                       {"end-to-end", Agent::kEndToEnd, false},
                                                       {"slider", Agent::kSlider, false},
                                                       {"tension-priors", Agent::kTension, false},
                                                       {"tension-slider", Agent::kTension, true}};
  return trainings;
}

std::vector<SweepJob> PlanSweep(const SweepSpec& spec) {
  if (spec.trainings.empty()) throw std::invalid_argument("PlanSweep: no trainings");
  if (spec.seeds.empty()) throw std::invalid_argument("PlanSweep: no seeds");
  std::vector<std::string> known;
  for (const SweepTraining& training : SweepTrainings()) known.push_back(training.name);
  for (const std::string& training : spec.trainings) {
    if (std::find(known.begin(), known.end(), training) == known.end()) {
      throw std::invalid_argument("PlanSweep: no training '" + training + "' (known: " + Join(known, ", ") + ")");
    }
  }
  const auto asked = [&](const std::string& name) {
    return std::find(spec.trainings.begin(), spec.trainings.end(), name) != spec.trainings.end();
  };
  // Each seed once, in the order given: a seed named twice would start two runs on one folder.
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed : spec.seeds) {
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
  }
  for (std::uint64_t seed : seeds) {
    const bool slider_trained = fs::exists(fs::path(spec.out_dir) / SeedFolder(seed) / "slider" / "training.txt");
    if (asked("tension-slider") && !asked("slider") && !slider_trained) {
      throw std::invalid_argument("PlanSweep: tension-slider trains on the seed's slider agent, which " + spec.out_dir +
                                  " does not hold for seed " + std::to_string(seed) + ": ask for slider too");
    }
  }
  std::vector<SweepJob> jobs;
  for (std::uint64_t seed : seeds) {
    int slider = -1;
    for (const SweepTraining& training : SweepTrainings()) {
      if (!asked(training.name)) continue;
      SweepJob job{training, seed, (fs::path(spec.out_dir) / SeedFolder(seed) / training.name).string(), {}};
      if (training.agent == cdpr::Agent::kSlider) slider = static_cast<int>(jobs.size());
      if (training.on_slider_agent && slider >= 0) job.after.push_back(slider);
      jobs.push_back(job);
    }
  }
  return jobs;
}

int RunSweep(const ExperimentConfig& config, const SweepSpec& spec,
             const std::function<void(const std::string&)>& report) {
  const std::vector<SweepJob> jobs = PlanSweep(spec);
  std::vector<std::vector<int>> after;
  for (const SweepJob& job : jobs) after.push_back(job.after);
  std::map<std::string, std::vector<double>> durations;
  // The jobs this process runs and reports: all, or its rank's.
  const std::vector<int> rank_of =
      spec.ranks != nullptr ? RanksOfJobs(after, spec.ranks->Size()) : std::vector<int>(jobs.size(), 0);
  const int rank = spec.ranks != nullptr ? spec.ranks->Rank() : 0;
  const int parallel = spec.ranks != nullptr ? 1 : spec.parallel;
  const auto mine = [&](std::size_t j) { return rank_of[j] == rank; };
  const std::string reporter =
      spec.ranks != nullptr ? StringPrintf("rcdpr sweep: rank %d of %d: ", rank, spec.ranks->Size()) : "rcdpr sweep: ";
  const std::string eta_of = spec.ranks != nullptr ? "the rank's jobs" : "the sweep";
  const std::size_t my_jobs = static_cast<std::size_t>(std::count(rank_of.begin(), rank_of.end(), rank));
  std::vector<bool> ended(jobs.size(), false);
  int ended_count = 0;
  const auto eta = [&]() {
    std::vector<std::string> remaining;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (mine(j) && !ended[j] && !Finished(jobs[j])) remaining.push_back(jobs[j].training.name);
    }
    return DescribeSweepEta(remaining, durations, parallel, eta_of);
  };
  const auto run = [&](int j) {
    const SweepJob& job = jobs[j];
    if (Finished(job)) return 0;
    fs::create_directories(job.directory);
    const std::string log_path = (fs::path(job.directory) / "train.log").string();
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> log(std::fopen(log_path.c_str(), "a"), &std::fclose);
    if (log == nullptr) throw std::runtime_error(log_path + ": cannot open the training log");
    TrainAgent(config, TrainingSpec(job, spec), [&log](const std::string& line) {
      std::fprintf(log.get(), "%s\n", line.c_str());
      std::fflush(log.get());
    });
    return 0;
  };
  const auto done = [&](int j, bool succeeded, double seconds) {
    ended[j] = true;
    ++ended_count;
    const SweepJob& job = jobs[j];
    // A job skipped as already done ends at once: not a duration.
    if (succeeded && seconds > 1.0) durations[job.training.name].push_back(seconds);
    report(StringPrintf("%s%d/%zu %s seed %llu %s in %.0f s (%s)%s", reporter.c_str(), ended_count, my_jobs,
                        job.training.name.c_str(), static_cast<unsigned long long>(job.seed),
                        succeeded ? "done" : "FAILED", seconds, job.directory.c_str(), eta().c_str()));
  };
  const int failed = spec.ranks != nullptr
                         ? RunJobsOnRanks(*spec.ranks, after, run, done)
                         : RunJobsInProcesses(static_cast<int>(jobs.size()), spec.parallel, after, run, done);
  if (spec.ranks != nullptr && !spec.ranks->IsRoot()) return failed;
  // The best actors, in the layout compare reads across seeds (once every rank has ended).
  for (const SweepJob& job : jobs) {
    if (!Finished(job)) continue;
    const fs::path into = fs::path(spec.out_dir) / "policies" / SeedFolder(job.seed);
    fs::create_directories(into);
    systems::WriteFileAtomically((into / (job.training.name + ".policy")).string(),
                                 ReadBytes(fs::path(job.directory) / "best.policy"), "RunSweep");
    systems::WriteFileAtomically((into / (job.training.name + ".txt")).string(),
                                 ReadBytes(fs::path(job.directory) / "training.txt"), "RunSweep");
  }
  // Each training's held-out evaluations over its seeds.
  if (!GnuplotAvailable()) {
    report(reporter + "gnuplot not found: no evaluations_<training>.png (install gnuplot-nox)");
    return failed;
  }
  for (const std::string& training : spec.trainings) {
    std::vector<std::string> runs, labels;
    for (const SweepJob& job : jobs) {
      if (job.training.name != training || !Finished(job)) continue;
      if (!fs::exists(fs::path(job.directory) / "evaluations.csv")) {
        // A run brought in from elsewhere with its policy and record only.
        report(reporter + job.directory + " has no evaluations.csv: left out of evaluations_" + training + ".png");
        continue;
      }
      runs.push_back(job.directory);
      labels.push_back(SeedFolder(job.seed));
    }
    if (runs.empty()) continue;
    const std::string png = (fs::path(spec.out_dir) / ("evaluations_" + training + ".png")).string();
    PlotSweepEvaluations(png, "rcdpr sweep: " + training + ", held-out evaluations", runs, labels);
    report(reporter + "wrote " + png);
  }
  return failed;
}

}  // namespace rcdpr::experiments
