// Builds against rcdpr::learning alone: a random-action rollout of Gym's pendulum, whose reward
// is -(theta^2 + 0.1 theta'^2 + 0.001 u^2) <= 0 and at most 16.27 per step in magnitude.
#include <cstdio>

#include "learning/environments/pendulum_env.h"

int main() {
  rcdpr::learning::PendulumEnv env;
  env.Reset(3);
  double total = 0.0;
  int steps = 0;
  for (bool done = false; !done; ++steps) {
    const auto& step = env.Step(Eigen::VectorXd::Constant(1, steps % 2 == 0 ? 2.0 : -2.0));
    if (!(step.reward <= 0.0 && step.reward >= -16.3)) return 1;
    total += step.reward;
    done = step.terminated || step.truncated;
  }
  std::printf("pendulum: %d steps, return %.3f\n", steps, total);
  return steps == 200 ? 0 : 1;
}
