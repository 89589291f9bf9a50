// TD3 throughput on Pendulum-v1 with 64-64 networks (the performance target: >= 8,000 environment
// steps/s single-threaded at batch 100, one gradient update per step), single-sample actor
// inference (< 2 us), and Eigen sgemm as the hand-written baseline that anchors the FLOP rate.
//
// FLOPs are counted analytically as 2 * in * out * batch per dense-layer matrix product (bias adds,
// activations, Adam and Polyak averaging are not counted; they are O(parameters) or O(units)):
//   critic update: target actor forward, 2 target critic forwards, 2 critic forwards, 2 critic
//                  backwards (weight gradients of every layer, input deltas of every layer but the first);
//   actor update (every policy_delay-th step): actor forward, critic 1 forward, critic 1 backward to
//                  its input (every layer), actor backward (weight gradients, deltas but the first);
//   plus the single-sample exploration forward of the actor per environment step.
// Counters: "MFLOP/step", "GFLOP/s" (wall clock) and "peak_share" = that rate over the best sgemm
// rate measured first (PeakFlopsPerSecond).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "learning/environments/pendulum_env.h"
#include "learning/networks/actor_policy.h"
#include "learning/replay/replay_buffer.h"
#include "learning/td3/td3_agent.h"
#include "learning/td3/td3_config.h"

namespace rcdpr::learning {
namespace {

double ProductFlops(const std::vector<int>& sizes, int batch, bool skip_first_layer = false) {
  double flops = 0.0;
  for (size_t l = skip_first_layer ? 1 : 0; l + 1 < sizes.size(); ++l) {
    flops += 2.0 * sizes[l] * sizes[l + 1] * batch;
  }
  return flops;
}

double FlopsPerStep(const Td3Agent& agent, int batch) {
  const std::vector<int>& actor = agent.actor().layer_sizes();
  const std::vector<int>& critic = agent.critic1().layer_sizes();
  const double critic_update = ProductFlops(actor, batch) + 4.0 * ProductFlops(critic, batch) +
                               2.0 * (ProductFlops(critic, batch) + ProductFlops(critic, batch, true));
  const double actor_update = ProductFlops(actor, batch) + 2.0 * ProductFlops(critic, batch) +
                              ProductFlops(actor, batch) + ProductFlops(actor, batch, true);
  return critic_update + actor_update / agent.config().policy_delay + ProductFlops(actor, 1);
}

// Single-threaded Eigen sgemm rate (flop/s): the best of three 0.2 s trials at each of n = 512,
// 768 and 1024. Several sizes because one size alone can hit a bad relative placement of the
// three matrices in the caches (512^3 ran at half speed in some processes here).
double PeakFlopsPerSecond() {
  static const double peak = [] {
    double best = 0.0;
    for (int n : {512, 768, 1024}) {
      const Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n);
      const Eigen::MatrixXf b = Eigen::MatrixXf::Random(n, n);
      Eigen::MatrixXf c(n, n);
      for (int trial = 0; trial < 3; ++trial) {
        int repetitions = 0;
        const auto start = std::chrono::steady_clock::now();
        double seconds = 0.0;
        while (seconds < 0.2) {
          c.noalias() = a * b;
          benchmark::DoNotOptimize(c.data());
          ++repetitions;
          seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        best = std::max(best, 2.0 * n * n * n * repetitions / seconds);
      }
    }
    return best;
  }();
  return peak;
}

// Wall-clock timer around a benchmark's loop, for the FLOP-rate counters.
class LoopTimer {
 public:
  LoopTimer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

void SetFlopCounters(benchmark::State& state, const LoopTimer& timer, double flops_per_iteration) {
  const double rate = flops_per_iteration * static_cast<double>(state.iterations()) / timer.seconds();
  state.counters["GFLOP/s"] = rate * 1e-9;
  state.counters["peak_share"] = rate / PeakFlopsPerSecond();
}

// The sgemm baseline: C (m x n) = A (m x k) * B (k x n).
void BM_Sgemm(benchmark::State& state) {
  const auto m = static_cast<int>(state.range(0));
  const auto k = static_cast<int>(state.range(1));
  const auto n = static_cast<int>(state.range(2));
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(m, k);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(k, n);
  Eigen::MatrixXf c(m, n);
  const LoopTimer timer;
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  SetFlopCounters(state, timer, 2.0 * m * k * n);
}
BENCHMARK(BM_Sgemm)
    ->Args({512, 512, 512})
    ->Args({768, 768, 768})
    ->Args({64, 64, 100})
    ->Args({64, 64, 256})
    ->Args({64, 100, 64});

// One environment step (exploration action, Pendulum step, replay insert) plus one TD3 update.
void BM_Td3PendulumStep(benchmark::State& state) {
  Td3Config config;
  config.actor_hidden_sizes = {64, 64};
  config.critic_hidden_sizes = {64, 64};
  const int batch_size = static_cast<int>(state.range(0));
  PendulumEnv environment;
  const ActionBounds bounds(environment.action_low().cast<float>(), environment.action_high().cast<float>());
  Td3Agent agent(environment.observation_size(), bounds, config, 0, batch_size);
  ReplayBuffer buffer(3, 1, 100000, 1);
  ReplayBatch batch(3, 1, batch_size);
  Eigen::VectorXf observation = environment.Reset(0).cast<float>();
  Eigen::VectorXf next_observation(3);
  Eigen::VectorXf action(1);
  Eigen::VectorXd action_double(1);
  uint64_t episode = 0;
  const auto step = [&](bool random) {
    if (random) {
      agent.CalcRandomAction(action);
    } else {
      agent.CalcExplorationAction(observation, action);
    }
    action_double = action.cast<double>();
    const StepResult& result = environment.Step(action_double);
    next_observation = result.observation.cast<float>();
    buffer.Add(observation, action, static_cast<float>(result.reward), next_observation, result.terminated);
    observation.swap(next_observation);
    if (result.terminated || result.truncated) observation = environment.Reset(++episode).cast<float>();
  };
  for (int i = 0; i < 1000; ++i) step(true);
  const LoopTimer timer;
  for (auto _ : state) {
    step(false);
    buffer.Sample(&batch);
    benchmark::DoNotOptimize(agent.Update(batch));
  }
  state.SetItemsProcessed(state.iterations());
  const double flops = FlopsPerStep(agent, batch_size);
  state.counters["MFLOP/step"] = flops * 1e-6;
  SetFlopCounters(state, timer, flops);
}
BENCHMARK(BM_Td3PendulumStep)->Arg(100)->Arg(256)->Unit(benchmark::kMicrosecond);

// One TD3 update of an rCDPR agent of Table I (the eq. (7) observation of 22 entries; 4 actions, or
// 8 for A_{ls,tau}) at its Table I batch: what a training step costs besides the simulation.
// Args: actions, batch.
void BM_Td3UpdateRcdpr(benchmark::State& state) {
  const int actions = static_cast<int>(state.range(0));
  const int batch_size = static_cast<int>(state.range(1));
  const ActionBounds bounds(Eigen::VectorXf::Constant(actions, -1.0f), Eigen::VectorXf::Constant(actions, 1.0f));
  Td3Agent agent(22, bounds, Td3Config{}, 0, batch_size);
  ReplayBuffer buffer(22, actions, 100000, 1);
  ReplayBatch batch(22, actions, batch_size);
  Eigen::VectorXf observation = Eigen::VectorXf::Random(22), next = Eigen::VectorXf::Random(22);
  Eigen::VectorXf action = Eigen::VectorXf::Random(actions);
  for (int i = 0; i < 20000; ++i) {
    observation = Eigen::VectorXf::Random(22);
    buffer.Add(observation, action, -1.0f, next, false);
  }
  const LoopTimer timer;
  for (auto _ : state) {
    buffer.Sample(&batch);
    benchmark::DoNotOptimize(agent.Update(batch));
  }
  const double flops = FlopsPerStep(agent, batch_size);
  state.counters["MFLOP/step"] = flops * 1e-6;
  SetFlopCounters(state, timer, flops);
}
BENCHMARK(BM_Td3UpdateRcdpr)
    ->Args({4, 512})
    ->Args({4, 1024})
    ->Args({4, 2048})
    ->Args({8, 2048})
    ->Unit(benchmark::kMicrosecond);

// The deployed policy: one observation in, one action out.
void BM_ActorInference(benchmark::State& state) {
  const Mlp actor({3, 64, 64, 1}, {Activation::kRelu, Activation::kRelu, Activation::kTanh}, 0);
  ActorPolicy policy(actor, ActionBounds(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f)));
  Eigen::VectorXf observation(3);
  observation << 0.3f, -0.9f, 1.5f;
  Eigen::VectorXf action(1);
  const LoopTimer timer;
  for (auto _ : state) {
    policy.CalcAction(observation, action);
    benchmark::DoNotOptimize(action.data());
    benchmark::ClobberMemory();
  }
  SetFlopCounters(state, timer, ProductFlops(actor.layer_sizes(), 1));
}
BENCHMARK(BM_ActorInference);

}  // namespace
}  // namespace rcdpr::learning

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("Eigen sgemm single-threaded peak (best of 512^3, 768^3, 1024^3): %.1f GFLOP/s\n",
              rcdpr::learning::PeakFlopsPerSecond() * 1e-9);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
