// Known-answer check of the TD3 implementation on Gym's Pendulum-v1.
//
//   pendulum_td3 [--seeds 0,1,2] [--steps 20000] [--batch 256] [--warmup 1000]
//
// 64-64 networks and the TD3 reference hyperparameters (Fujimoto et al. 2018, TD3.py/main.py:
// Adam 3e-4 for actor and critics, discount 0.99, tau 0.005, policy noise 0.2, noise clip 0.5,
// policy delay 2, exploration noise 0.1, batch 256) with one change: the reference's 25,000
// warm-up steps exceed the whole 20,000-step budget, so the warm-up is 1,000 steps (5 episodes).
// Evaluation every 5,000 steps with 10 noise-free episodes (fixed seeds). Published TD3 results on
// Pendulum are around -150 to -200; the check passes when every seed reaches a mean evaluation
// return above -250 within the step budget. Exits 1 if a seed misses it, 2 on bad arguments.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "learning/environments/pendulum_env.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "learning/td3/td3_agent.h"
#include "learning/td3/td3_config.h"

namespace {

constexpr double kPassReturn = -250.0;

struct Options {
  std::vector<uint64_t> seeds{0, 1, 2};
  int64_t steps = 20000;
  int batch = 256;
  int64_t warmup = 1000;
};

[[noreturn]] void Usage(const std::string& problem) {
  std::fprintf(stderr,
               "pendulum_td3: %s\nusage: pendulum_td3 [--seeds 0,1,2] [--steps 20000] [--batch 256] "
               "[--warmup 1000]\n",
               problem.c_str());
  std::exit(2);
}

int64_t ParseInteger(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 0) Usage(flag + " expects a non-negative integer, got '" + text + "'");
  return value;
}

Options ParseOptions(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) Usage("missing value after " + flag);
    const std::string value = argv[++i];
    if (flag == "--seeds") {
      options.seeds.clear();
      size_t begin = 0;
      while (begin <= value.size()) {
        const size_t comma = value.find(',', begin);
        options.seeds.push_back(static_cast<uint64_t>(ParseInteger(flag, value.substr(begin, comma - begin))));
        if (comma == std::string::npos) break;
        begin = comma + 1;
      }
    } else if (flag == "--steps") {
      options.steps = ParseInteger(flag, value);
    } else if (flag == "--batch") {
      options.batch = static_cast<int>(ParseInteger(flag, value));
    } else if (flag == "--warmup") {
      options.warmup = ParseInteger(flag, value);
    } else {
      Usage("unknown option " + flag);
    }
  }
  if (options.steps <= 0 || options.batch <= 0) Usage("--steps and --batch must be positive");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  using rcdpr::learning::EvaluationReport;
  using rcdpr::learning::OffPolicyConfig;
  using rcdpr::learning::OffPolicyTrainer;
  using rcdpr::learning::PendulumEnv;
  using rcdpr::learning::Td3Agent;
  using rcdpr::learning::Td3Config;

  const Options options = ParseOptions(argc, argv);
  std::printf(
      "TD3 on Pendulum-v1: 64-64 networks, batch %d, %lld steps, warm-up %lld, evaluation every 5000 "
      "steps on 10 episodes, pass above %.0f\n",
      options.batch, static_cast<long long>(options.steps), static_cast<long long>(options.warmup), kPassReturn);
  bool all_passed = true;
  for (uint64_t seed : options.seeds) {
    Td3Config td3;
    td3.actor_hidden_sizes = {64, 64};
    td3.critic_hidden_sizes = {64, 64};
    OffPolicyConfig loop;
    loop.batch_size = options.batch;
    loop.warmup_steps = options.warmup;
    loop.max_env_steps = options.steps;
    loop.episodes = static_cast<int>(options.steps);
    loop.evaluation_period_steps = 5000;
    loop.evaluation_seeds = {1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009};
    loop.seed = seed;
    PendulumEnv environment;
    PendulumEnv evaluation_environment;
    OffPolicyTrainer trainer(&environment, Td3Agent::Factory(td3), loop, &evaluation_environment);
    std::vector<EvaluationReport> curve;
    rcdpr::learning::OffPolicyCallbacks callbacks;
    callbacks.on_evaluation = [&](const EvaluationReport& report) {
      curve.push_back(report);
      std::printf("  seed %llu  step %6lld  mean return %8.1f%s\n", static_cast<unsigned long long>(seed),
                  static_cast<long long>(report.env_steps), report.mean_return, report.is_best ? "  (best)" : "");
      std::fflush(stdout);
      return true;
    };
    const auto summary = trainer.Train(callbacks);
    if (curve.empty() || curve.back().env_steps != summary.env_steps) curve.push_back(trainer.Evaluate());
    const double final_return = curve.back().mean_return;
    double best_return = curve.front().mean_return;
    for (const EvaluationReport& report : curve) best_return = std::max(best_return, report.mean_return);
    const bool passed = best_return > kPassReturn;
    all_passed = all_passed && passed;
    std::printf("seed %llu: final return %.1f, best %.1f, %lld steps in %.2f s (%.0f steps/s): %s\n",
                static_cast<unsigned long long>(seed), final_return, best_return,
                static_cast<long long>(summary.env_steps), summary.wall_time_s,
                static_cast<double>(summary.env_steps) / summary.wall_time_s, passed ? "PASS" : "FAIL");
    std::fflush(stdout);
  }
  std::printf("%s\n", all_passed ? "all seeds passed" : "some seeds missed the bar");
  return all_passed ? 0 : 1;
}
