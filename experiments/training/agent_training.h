#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"

namespace rcdpr::experiments {

// One training run of an agent of Table I (rcdpr train).
struct AgentTrainingSpec {
  cdpr::Agent agent = cdpr::Agent::kTau;
  // Tension agent: sliders from this slider policy (pi4) instead of the Ipopt priors (pi3).
  std::string slider_policy;
  std::uint64_t seed = 0;       // networks, exploration, replay sampling, episode references
  std::optional<int> episodes;  // default: Table I's, or the configuration's override
  std::string resume;           // a checkpoint to continue from (same configuration)
  // Fine-tuning: start from the actor of this policy file (LoadInitialActor: the same agent, robot,
  // slider source and observation scaling), with its network shape and observation, and the
  // agent's settings with learning.fine_tuning.td3 on top; a resumed fine-tuning run names it again.
  std::string init_policy;
  std::string out_dir;
  // Replace a run that out_dir already holds (else that is an error, unless this run resumes it).
  bool overwrite = false;
  std::string config_path;  // recorded in the checkpoint and the policies
  std::string command;      // the command line, recorded in training.txt
};

// Trains `spec.agent` with TD3 (learning::OffPolicyTrainer over a Td3Agent) on its environment (MakeAgentEnvironment)
// and the agent's settings of config.learning, evaluating on the held-out references. The folder
// spec.out_dir is locked for the run (TrainingFolder: one run at a time, an earlier run kept
// unless resumed or overwritten); a resumed checkpoint must have been trained with this
// configuration (TrainingFields: a difference is an error naming the fields). It writes into
// spec.out_dir: checkpoint.ckpt (resumable; every learning.checkpoint_every_episodes episodes
// and at the end), policy.policy (the latest actor), best.policy (the best on the held-out
// references, the last evaluation at the end of training included; both record the agent and
// the robot they were trained with, see CheckActorFits), learning_curve.csv and
// evaluations.csv (TrainingRecord, continued across resumes), learning_curve.png (with gnuplot)
// and training.txt, all atomically. `report` receives a progress line every 10 episodes and after
// every evaluation. A fine-tuning run (spec.init_policy) evaluates its starting actor first, so its
// best.policy is never below the start on the held-out references' return. Returns the text of
// training.txt.
std::string TrainAgent(const ExperimentConfig& config, const AgentTrainingSpec& spec,
                       const std::function<void(const std::string& line)>& report);

// learning_curve.png in `directory` from its learning_curve.csv and evaluations.csv (gnuplot).
void PlotLearningCurve(const std::string& directory, const std::string& title);

}  // namespace rcdpr::experiments
