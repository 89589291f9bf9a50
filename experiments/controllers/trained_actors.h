#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "learning/networks/actor_policy.h"

namespace rcdpr::experiments {

// The trained actors an experiment runs, loaded once from the policies folder: every file that the
// chosen controllers declare (ControllerNeeds::actors), each checked against its agent's
// observation and action sizes, the agent it was trained as and the robot and control period it
// was trained with (CheckActorFits: an actor of another agent or robot is an error). Shared by all runs of the
// experiment (an ActorPolicy is copied into each PolicyBlock's context, so one loaded file serves every thread and
// process).
class TrainedActors {
 public:
  TrainedActors() = default;
  // From a folder of training seeds (seed-<n> subfolders, FindPolicySets), the lowest seed's
  // actors; directory() tells which folder was read. Throws std::runtime_error naming a missing or
  // mismatched file (and the files the controllers need), and std::invalid_argument when two
  // controllers declare one file as different agents.
  static TrainedActors Load(const std::string& directory, const std::vector<const ControllerDefinition*>& controllers,
                            const ExperimentConfig& config);

  // The actor of `file` as declared; throws std::logic_error when it was not loaded (a controller
  // used an actor it did not declare).
  const learning::ActorPolicy& Get(const std::string& file) const;
  cdpr::Agent AgentOf(const std::string& file) const;
  const std::string& directory() const { return directory_; }  // the folder the actors came from

 private:
  struct Entry {
    cdpr::Agent agent;
    std::shared_ptr<const learning::ActorPolicy> policy;
  };
  const Entry& Find(const std::string& file) const;

  std::string directory_;
  std::map<std::string, Entry> actors_;
};

}  // namespace rcdpr::experiments
