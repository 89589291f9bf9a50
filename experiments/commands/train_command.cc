#include "experiments/commands/train_command.h"

#include <cstdio>
#include <iostream>

#include "experiments/commands/command_line.h"
#include "experiments/commands/run_flags.h"
#include "experiments/config/shipped_files.h"
#include "experiments/imitation/imitation_training.h"
#include "experiments/training/agent_training.h"

namespace rcdpr::experiments {

namespace {

// The flags every run reads, TD3's and a student's alike, into its spec.
template <class Spec>
void ReadRunFlags(const CommandLine& line, const std::vector<std::string>& arguments, Spec* spec) {
  try {
    spec->agent = cdpr::ParseAgent(line.Get("agent"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(line.command() + ": --agent: " + e.what());
  }
  if (line.Has("slider-policy")) spec->slider_policy = line.Get("slider-policy");
  if (!spec->slider_policy.empty() && spec->agent != cdpr::Agent::kTension) {
    throw UsageError(line.command() + ": --slider-policy goes with --agent tension");
  }
  spec->seed = line.GetUnsigned("seed");
  if (line.Has("resume")) spec->resume = line.Get("resume");
  spec->out_dir = line.Get("out");
  spec->overwrite = line.GetSwitch("force");
  spec->config_path = line.Get("config");
  spec->command = CommandText(line, arguments);
}

void PrintProgress(const std::string& text) { std::fprintf(stderr, "%s\n", text.c_str()); }

// The imitation run of `line` (--teacher given).
int RunImitation(const CommandLine& line, const ControllerRegistry& registry,
                 const std::vector<std::string>& arguments) {
  ImitationTrainingSpec spec;
  ReadRunFlags(line, arguments, &spec);
  if (spec.agent != cdpr::Agent::kTau && spec.agent != cdpr::Agent::kTension) {
    throw UsageError(line.command() + ": --teacher goes with --agent tau or tension (a student learns tensions)");
  }
  if (line.Given("episodes")) throw UsageError(line.command() + ": --episodes is TD3's; a student trains --rounds");
  spec.teacher = line.Get("teacher");
  try {
    registry.Get(spec.teacher);
  } catch (const std::invalid_argument& e) {
    throw UsageError(line.command() + ": --teacher: " + e.what());
  }
  spec.teacher_policies = line.Get("teacher-policies");
  spec.loss = line.Get("loss");
  if (spec.loss != "mse" && spec.loss != "wrench") {
    throw UsageError(line.command() + ": --loss: expected mse or wrench, got '" + spec.loss + "'");
  }
  try {
    spec.observation = cdpr::ParseObservationVariant(line.Get("observation"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(line.command() + ": --observation: " + e.what());
  }
  if (line.Has("rounds")) spec.rounds = static_cast<int>(line.GetInt("rounds", 1, 10000));
  std::cout << TrainImitation(LoadExperimentConfig(spec.config_path), registry, spec, PrintProgress);
  return 0;
}

}  // namespace

int RunTrainCommand(const std::string& program, const ControllerRegistry& registry,
                    const std::vector<std::string>& arguments) {
  CommandLine line(
      program + " train",
      "Trains one TD3 agent of Table I on random references (a new seeded trajectory every episode):\n"
      "  tau         A_tau: tensions only, sliders fixed at 0, reward eq. (9)\n"
      "  end-to-end  A_{ls,tau}: sliders and tensions, reward eq. (8), episodes from initial-point sliders\n"
      "  slider      dA_ls: sliders imitating the Ipopt priors, reward eq. (10), tensions by computed torque\n"
      "  tension     dA_tau: tensions, reward eq. (11), sliders from the priors or from --slider-policy\n"
      "Table I's episodes, learning rates, buffer and batch are the defaults; the configuration's learning\n"
      "section overrides any TD3 field (learning.td3 for all agents, then learning.agents.NAME.td3, and for\n"
      "the tension agent on the priors learning.agents.tension.on_priors.td3 on top). Writes to DIR:\n"
      "checkpoint.ckpt (resumable), policy.policy (latest actor), best.policy (best on the held-out\n"
      "evaluation references), learning_curve.csv, evaluations.csv, learning_curve.png and\n"
      "training.txt; checkpoints every learning.checkpoint_every_episodes episodes and at the end,\n"
      "atomically. Progress on stderr.\n"
      "With --teacher NAME, a student instead learns the tension block of the registered controller NAME by\n"
      "DAgger (learning.imitation: rounds of episodes in which the teacher acts with a decaying share, every\n"
      "visited state labelled with the teacher's tensions, the aggregated dataset fitted with Adam) in the slot\n"
      "of --agent tau (sliders at 0) or tension (priors, or --slider-policy), with --loss wrench (tension errors\n"
      "weighed by the pose error they cause) or mse, on --observation eq7 or feedforward (eq. (7) and the\n"
      "desired acceleration). Same files; checkpoints after every round; evaluations.csv has a row per round.\n"
      "With --init-policy FILE, TD3 starts from that policy's actor (fine-tuning, e.g. of a student): the same\n"
      "agent, robot and slider source, its network shape and observation, the agent's settings with\n"
      "learning.fine_tuning.td3 on top (a gentler actor, little exploration, critics first); the start is\n"
      "evaluated first, so best.policy is never below it on the held-out references' return.",
      {{"agent", "NAME", "tau, end-to-end, slider or tension", "", true},
       {"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"out", "DIR", "output directory (created if needed)", "", true},
       {"seed", "N", "training seed (networks, noise, replay, episode references)", "0"},
       {"episodes", "N", "episodes to train (default: Table I, or the configuration)", ""},
       {"resume", "CKPT", "continue from this checkpoint (same configuration)", ""},
       {"force", "", "replace the run DIR holds (else refused unless --resume continues it)", ""},
       {"slider-policy", "FILE", "tension agent: sliders from this slider policy (pi4) instead of the priors", ""},
       {"teacher", "NAME", "train a student of this registered controller's tension block (DAgger)", ""},
       {"teacher-policies", "DIR", "student: the folder of training seeds the teacher's own actors load from",
        ShippedPath("policies")},
       {"loss", "NAME", "student: wrench or mse", "wrench"},
       {"observation", "NAME", "student: eq7 or feedforward", "eq7"},
       {"rounds", "N", "student: DAgger rounds (default: the configuration's learning.imitation)", ""},
       {"init-policy", "FILE", "TD3: start from this policy's actor (fine-tuning; name it again with --resume)", ""}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  if (line.Has("teacher")) {
    if (line.Given("init-policy"))
      throw UsageError(line.command() + ": --init-policy is TD3's; it goes without --teacher");
    return RunImitation(line, registry, arguments);
  }
  for (const char* flag : {"rounds", "loss", "observation", "teacher-policies"}) {
    if (line.Given(flag)) throw UsageError(line.command() + ": --" + std::string(flag) + " goes with --teacher");
  }
  AgentTrainingSpec spec;
  ReadRunFlags(line, arguments, &spec);
  if (line.Has("episodes")) spec.episodes = static_cast<int>(line.GetInt("episodes", 1, 1000000));
  if (line.Has("init-policy")) spec.init_policy = line.Get("init-policy");
  std::cout << TrainAgent(LoadExperimentConfig(spec.config_path), spec, PrintProgress);
  return 0;
}

}  // namespace rcdpr::experiments
