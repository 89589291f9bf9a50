#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// One imitation run (rcdpr train --teacher): a tension student of the policy format learns, by
// DAgger (learning::DaggerTrainer), the tension block of a registered controller.
struct ImitationTrainingSpec {
  // The student's slot, as for TD3: tau (sliders fixed at 0) or tension (sliders from the priors,
  // or from `slider_policy`). Its sliders are the slot's, whatever the teacher's own are.
  cdpr::Agent agent = cdpr::Agent::kTau;
  std::string slider_policy;
  // The registered controller whose tension block teaches (e.g. computed-torque, pi0,
  // ct-slider-agent), and the folder of training seeds its declared actors load from.
  std::string teacher = "computed-torque";
  std::string teacher_policies;
  std::string loss = "wrench";  // "mse" or "wrench" (cdpr::WrenchSpaceLoss)
  cdpr::ObservationVariant observation = cdpr::ObservationVariant::kEq7;
  std::uint64_t seed = 0;     // the student, the mixing, the shuffles, the episode references
  std::optional<int> rounds;  // default: config.learning.imitation.dagger.rounds
  std::string resume;         // a checkpoint to continue from (same configuration and settings)
  std::string out_dir;
  bool overwrite = false;
  std::string config_path;  // recorded in the checkpoint and the policies
  std::string command;      // the command line, recorded in training.txt
};

// The tension block of the registered controller `name`, built from the configuration (its
// actors from `policies`, a folder of training seeds, when it declares any; its priors solved
// online). Throws std::invalid_argument naming the controller when it is unknown or runs one
// combined block (no separate tension block).
std::unique_ptr<systems::System> MakeTeacherBlock(const ExperimentConfig& config, const ControllerRegistry& registry,
                                                  const std::string& name, const std::string& policies);

// Trains the student with config.learning.imitation's DAgger settings, evaluating it after every
// round on the held-out references (the undiscounted return of the slot's reward, as TD3's agents
// are chosen). The folder is held as TrainAgent holds it (one run at a time, an earlier run kept
// unless resumed or overwritten) and receives the same files: checkpoint.ckpt (resumable, after
// every round), policy.policy, best.policy (both record the agent, the robot, the observation, the
// teacher and the loss), learning_curve.csv (the collection episodes), evaluations.csv (one row
// per round), learning_curve.png and training.txt. `report` receives a line per round with an ETA.
// Returns the text of training.txt.
std::string TrainImitation(const ExperimentConfig& config, const ControllerRegistry& registry,
                           const ImitationTrainingSpec& spec,
                           const std::function<void(const std::string& line)>& report);

}  // namespace rcdpr::experiments
