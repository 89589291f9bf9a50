#include "experiments/robustness/robustness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "experiments/controllers/shared_reference.h"
#include "experiments/controllers/trained_actors.h"
#include "experiments/parallel/rank_work.h"
#include "experiments/parallel/worker_processes.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

bool AllFinite(const ControllerRun& run) {
  bool finite = std::isfinite(run.compute_us_per_step);
  for (const cdpr::EpisodeMetricInfo& info : cdpr::EpisodeMetricList()) {
    finite = finite && std::isfinite(run.metrics.*info.member);
  }
  return finite;
}

// One run of the study as it travels from a worker to the collector.
struct Record {
  std::int64_t axis, level, controller, set, reference;
  StudyRun run;
};
static_assert(std::is_trivially_copyable_v<Record>, "records travel between processes as bytes");

}  // namespace

const char* RunOutcomeName(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kCompleted: return "completed";
    case RunOutcome::kDiverged: return "diverged";
    case RunOutcome::kFailed: return "failed";
  }
  return "unknown";
}

bool HasLearnedTensions(const ControllerDefinition& controller) {
  return std::any_of(controller.needs.actors.begin(), controller.needs.actors.end(),
                     [](const ActorFile& actor) { return actor.agent != cdpr::Agent::kSlider; });
}

void RobustnessResult::Allocate() {
  first_level_.clear();
  std::size_t levels = 0;
  for (const RobustnessAxis& axis : study.axes) {
    first_level_.push_back(levels);
    levels += axis.levels.size();
  }
  runs_.assign(levels * controllers.size() * set_labels.size() * seeds.size(), StudyRun{});
}

std::size_t RobustnessResult::Index(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set,
                                    std::size_t reference) const {
  if (axis >= study.axes.size() || level >= study.axes[axis].levels.size() || controller >= controllers.size() ||
      set >= SetsOf(controller) || reference >= seeds.size()) {
    throw std::out_of_range("RobustnessResult::At: no such run");
  }
  return (((first_level_[axis] + level) * controllers.size() + controller) * set_labels.size() + set) * seeds.size() +
         reference;
}

const StudyRun& RobustnessResult::At(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set,
                                     std::size_t reference) const {
  return runs_[Index(axis, level, controller, set, reference)];
}

StudyRun& RobustnessResult::At(std::size_t axis, std::size_t level, std::size_t controller, std::size_t set,
                               std::size_t reference) {
  return runs_[Index(axis, level, controller, set, reference)];
}

RobustnessResult RunRobustness(const ControllerRegistry& registry, const ExperimentConfig& config,
                               const RobustnessSpec& spec, const std::vector<PolicySet>& sets) {
  if (spec.controllers.empty()) throw std::invalid_argument("RunRobustness: no controllers");
  if (spec.study.axes.empty()) throw std::invalid_argument("RunRobustness: a study without axes");
  if (spec.references < 1) throw std::invalid_argument("RunRobustness: needs at least one reference");
  if (spec.workers < 0) throw std::invalid_argument("RunRobustness: a negative number of workers");
  if (sets.empty()) throw std::invalid_argument("RunRobustness: no sets of trained actors");
  RobustnessResult result;
  result.study = spec.study;
  std::vector<const ControllerDefinition*> controllers;
  for (const std::string& name : spec.controllers) {
    controllers.push_back(&registry.Get(name));
    result.controllers.push_back(name);
    result.descriptions.push_back(controllers.back()->description);
    result.learned.push_back(HasLearnedTensions(*controllers.back()));
    result.per_set.push_back(!controllers.back()->needs.actors.empty());
  }
  std::vector<TrainedActors> actors;
  for (const PolicySet& set : sets) {
    actors.push_back(TrainedActors::Load(set.directory, controllers, config));
    result.set_labels.push_back(set.label);
  }
  for (long t = 0; t < spec.references; ++t) result.seeds.push_back(spec.first_seed + static_cast<std::uint64_t>(t));
  result.divergence_mm = 1000.0 * config.learning.max_position_error_m;
  result.Allocate();
  const long cores = std::max(1u, std::thread::hardware_concurrency());
  result.on_ranks = spec.ranks != nullptr;
  result.workers = spec.ranks != nullptr
                       ? spec.ranks->Size()
                       : static_cast<int>(std::min<long>(spec.workers == 0 ? cores : spec.workers, spec.references));
  const int workers = result.workers;
  const auto start = std::chrono::steady_clock::now();
  const auto work = [&](int worker, const EmitRecord& emit) {
    optim::InitialPointOptimizer initial_point(cdpr::CdprModel(config.cdpr.robot), config.prior);
    const cdpr::ClosedLoop probe = MakeReferenceProbe(config);
    for (long t = worker; t < spec.references; t += workers) {
      SharedReference reference(config, probe, result.seeds[t], &initial_point);
      for (std::size_t a = 0; a < spec.study.axes.size(); ++a) {
        const RobustnessAxis& axis = spec.study.axes[a];
        for (std::size_t l = 0; l < axis.levels.size(); ++l) {
          const ExperimentConfig at = ConfigAtLevel(config, axis, l, result.seeds[t]);
          for (std::size_t c = 0; c < controllers.size(); ++c) {
            for (std::size_t s = 0; s < result.SetsOf(c); ++s) {
              Record record{static_cast<std::int64_t>(a),
                            static_cast<std::int64_t>(l),
                            static_cast<std::int64_t>(c),
                            static_cast<std::int64_t>(s),
                            t,
                            {}};
              try {
                record.run.run = RunController(*controllers[c], at, actors[s], &reference);
                if (!AllFinite(record.run.run)) throw std::runtime_error("a metric is not finite");
                if (record.run.run.metrics.max_position_error_mm > result.divergence_mm) {
                  record.run.outcome = RunOutcome::kDiverged;
                }
              } catch (const std::exception& e) {
                record.run = {{}, RunOutcome::kFailed};
                std::fprintf(stderr, "robustness: %s (%s) at %s = %s, reference %llu: failed: %s\n",
                             controllers[c]->name.c_str(), result.set_labels[s].c_str(), axis.name.c_str(),
                             systems::FormatShortest(axis.levels[l]).c_str(),
                             static_cast<unsigned long long>(result.seeds[t]), e.what());
              }
              emit(std::string(reinterpret_cast<const char*>(&record), sizeof(record)));
            }
          }
        }
      }
    }
  };
  long received = 0;
  const auto receive = [&](int, const std::string& bytes) {
    Record record;
    if (bytes.size() != sizeof(record)) throw std::runtime_error("RunRobustness: a worker sent a malformed record");
    std::memcpy(&record, bytes.data(), sizeof(record));
    result.At(record.axis, record.level, record.controller, record.set, record.reference) = record.run;
    ++received;
  };
  if (spec.ranks != nullptr) {
    RunWorkOnRanks(*spec.ranks, work, receive);
  } else {
    RunInWorkerProcesses(workers, work, receive);
  }
  long expected = 0;
  for (const RobustnessAxis& axis : spec.study.axes) {
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      expected += static_cast<long>(axis.levels.size() * result.SetsOf(c)) * spec.references;
    }
  }
  if ((spec.ranks == nullptr || spec.ranks->IsRoot()) && received != expected) {
    throw std::runtime_error("RunRobustness: the workers returned " + std::to_string(received) + " of " +
                             std::to_string(expected) + " runs");
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rcdpr::experiments
