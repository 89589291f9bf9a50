// The C++ side of examples/python/step_rate.py: the tau agent's environment (A_tau's MDP, as
// `rcdpr train --agent tau` trains it) stepped with uniformly random actions, episodes of seeds
// 0, 1, ..., resets included; prints environment steps per second. Usage: env_step_rate [episodes]
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "experiments/training/agent_environment.h"

using namespace rcdpr;

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::stoi(argv[1]) : 2000;
  const experiments::ExperimentConfig config =
      experiments::LoadExperimentConfig(experiments::ShippedPath("config/default.yaml"));
  cdpr::CdprEnvironment environment = experiments::MakeAgentEnvironment(config, cdpr::Agent::kTau, "");
  learning::Environment& env = *environment.env;
  std::mt19937_64 engine(0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::VectorXd action(env.action_size());
  long steps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int episode = 0; episode < episodes; ++episode) {
    env.Reset(static_cast<std::uint64_t>(episode));
    for (;;) {
      for (int i = 0; i < action.size(); ++i) {
        action[i] = env.action_low()[i] + uniform(engine) * (env.action_high()[i] - env.action_low()[i]);
      }
      const learning::StepResult& result = env.Step(action);
      ++steps;
      if (result.terminated || result.truncated) break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("C++: %.0f steps/s (%ld steps in %d episodes, %.2f s)\n", steps / seconds, steps, episodes, seconds);
  return 0;
}
