#include "experiments/comparison/comparison.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "experiments/controllers/trained_actors.h"
#include "experiments/parallel/rank_work.h"
#include "experiments/parallel/worker_processes.h"

namespace rcdpr::experiments {

ComparisonResult RunComparison(const ControllerRegistry& registry, const ExperimentConfig& config,
                               const ComparisonSpec& spec) {
  if (spec.controllers.empty()) throw std::invalid_argument("RunComparison: no controllers to compare");
  if (spec.references < 1) throw std::invalid_argument("RunComparison: needs at least one reference");
  if (spec.workers < 0) throw std::invalid_argument("RunComparison: a negative number of workers");
  ComparisonResult result;
  std::vector<const ControllerDefinition*> controllers;
  for (const std::string& name : spec.controllers) {
    controllers.push_back(&registry.Get(name));
    result.controllers.push_back(name);
    result.descriptions.push_back(controllers.back()->description);
  }
  const TrainedActors actors = TrainedActors::Load(spec.policies_dir, controllers, config);
  const long count = spec.references;
  for (long t = 0; t < count; ++t) result.seeds.push_back(spec.first_seed + static_cast<std::uint64_t>(t));
  result.runs.assign(controllers.size(), std::vector<ControllerRun>(count));
  const long cores = std::max(1u, std::thread::hardware_concurrency());
  result.on_ranks = spec.ranks != nullptr;
  result.workers = spec.ranks != nullptr
                       ? spec.ranks->Size()
                       : static_cast<int>(std::min<long>(spec.workers == 0 ? cores : spec.workers, count));

  struct Record {
    std::int64_t controller, reference;
    ControllerRun run;
  };
  static_assert(std::is_trivially_copyable_v<Record>, "records travel between processes as bytes");
  if (!spec.trajectory_dir.empty()) std::filesystem::create_directories(spec.trajectory_dir);
  const auto start = std::chrono::steady_clock::now();
  long received = 0;
  const int workers = result.workers;
  const auto work = [&](int worker, const EmitRecord& emit) {
    optim::InitialPointOptimizer initial_point(cdpr::CdprModel(config.cdpr.robot), config.prior);
    const cdpr::ClosedLoop probe = MakeReferenceProbe(config);
    for (long t = worker; t < count; t += workers) {
      SharedReference reference(config, probe, result.seeds[t], &initial_point);
      for (std::size_t c = 0; c < controllers.size(); ++c) {
        const std::string log_csv =
            t == 0 && !spec.trajectory_dir.empty()
                ? (std::filesystem::path(spec.trajectory_dir) / ("trajectory_" + controllers[c]->name + ".csv"))
                      .string()
                : "";
        Record record{static_cast<std::int64_t>(c), t, {}};
        try {
          record.run =
              RunController(*controllers[c], config, actors, &reference, log_csv,
                            spec.figure_title_prefix + ": " + controllers[c]->name + " " + controllers[c]->description);
        } catch (const std::exception& e) {
          throw std::runtime_error(controllers[c]->name + ", reference " + std::to_string(result.seeds[t]) + ": " +
                                   e.what());
        }
        emit(std::string(reinterpret_cast<const char*>(&record), sizeof(record)));
      }
    }
  };
  const auto receive = [&](int, const std::string& bytes) {
    Record record;
    if (bytes.size() != sizeof(record)) throw std::runtime_error("RunComparison: a worker sent a malformed record");
    std::memcpy(&record, bytes.data(), sizeof(record));
    result.runs.at(record.controller).at(record.reference) = record.run;
    ++received;
  };
  if (spec.ranks != nullptr) {
    RunWorkOnRanks(*spec.ranks, work, receive);
  } else {
    RunInWorkerProcesses(workers, work, receive);
  }
  const long expected = static_cast<long>(controllers.size()) * count;
  if ((spec.ranks == nullptr || spec.ranks->IsRoot()) && received != expected) {
    throw std::runtime_error("RunComparison: the workers returned " + std::to_string(received) + " of " +
                             std::to_string(expected) + " runs");
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<ComparisonResult> RunComparisons(const ControllerRegistry& registry, const ExperimentConfig& config,
                                             const ComparisonSpec& spec, const std::vector<PolicySet>& sets) {
  if (sets.empty()) throw std::invalid_argument("RunComparisons: no sets of trained actors");
  std::vector<ComparisonResult> results;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    ComparisonSpec one = spec;
    one.policies_dir = sets[k].directory;
    if (k > 0) one.trajectory_dir.clear();
    results.push_back(RunComparison(registry, config, one));
    results.back().policy_set = sets[k].label;
  }
  return results;
}

}  // namespace rcdpr::experiments
