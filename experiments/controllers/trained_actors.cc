#include "experiments/controllers/trained_actors.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "cdpr/learning/observation.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/training/training_setting.h"

namespace rcdpr::experiments {

TrainedActors TrainedActors::Load(const std::string& directory,
                                  const std::vector<const ControllerDefinition*>& controllers,
                                  const ExperimentConfig& config) {
  TrainedActors trained;
  trained.directory_ = FindPolicySets(directory).front().directory;
  std::vector<std::pair<const ControllerDefinition*, ActorFile>> wanted;
  std::string needed;
  for (const ControllerDefinition* controller : controllers) {
    for (const ActorFile& actor : controller->needs.actors) {
      for (const auto& [other, earlier] : wanted) {
        if (earlier.file == actor.file && earlier.agent != actor.agent) {
          throw std::invalid_argument("policy file '" + actor.file + "' is declared as agent " +
                                      cdpr::AgentName(earlier.agent) + " by controller " + other->name +
                                      " and as agent " + cdpr::AgentName(actor.agent) + " by controller " +
                                      controller->name);
        }
      }
      wanted.emplace_back(controller, actor);
      if (needed.find(actor.file) == std::string::npos) needed += (needed.empty() ? "" : ", ") + actor.file;
    }
  }
  for (const auto& [controller, actor] : wanted) {
    if (trained.actors_.count(actor.file) != 0) continue;
    const std::filesystem::path path = std::filesystem::path(trained.directory_) / actor.file;
    if (!std::filesystem::exists(path)) {
      throw std::runtime_error(path.string() + ": no such policy file (the chosen controllers need " + needed +
                               "; make them with rcdpr train)");
    }
    auto policy = std::make_shared<const learning::ActorPolicy>(
        cdpr::PolicyBlock::LoadPolicy(path.string(), cdpr::ActionSizeOf(actor.agent)));
    CheckActorFits(*policy, path.string(), actor.agent, config);
    // A tension actor runs on the sliders it was trained on: a controller on the priors (pi3) or on
    // a slider actor (pi4) says which.
    const ControllerNeeds& needs = controller->needs;
    const bool on_slider_actor = std::any_of(needs.actors.begin(), needs.actors.end(),
                                             [](const ActorFile& a) { return a.agent == cdpr::Agent::kSlider; });
    if (actor.agent == cdpr::Agent::kTension && (needs.slider_priors || on_slider_actor)) {
      CheckSliderSource(*policy, path.string(), needs.slider_priors, "controller " + controller->name + "'s");
    }
    trained.actors_.emplace(actor.file, Entry{actor.agent, std::move(policy)});
  }
  return trained;
}

const TrainedActors::Entry& TrainedActors::Find(const std::string& file) const {
  const auto found = actors_.find(file);
  if (found == actors_.end()) {
    throw std::logic_error("TrainedActors: no actor '" + file +
                           "' was loaded; a controller must declare the actors it runs in ControllerNeeds::actors");
  }
  return found->second;
}

const learning::ActorPolicy& TrainedActors::Get(const std::string& file) const { return *Find(file).policy; }

cdpr::Agent TrainedActors::AgentOf(const std::string& file) const { return Find(file).agent; }

}  // namespace rcdpr::experiments
