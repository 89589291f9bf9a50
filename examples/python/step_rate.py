"""Environment steps per second from Python: the tau agent's environment (A_tau's MDP, as `rcdpr
train --agent tau` trains it) through rcdpr.gym with uniformly random actions, episodes of seeds
0, 1, ..., resets included. Its C++ twin is python/benchmarks/env_step_rate.cc (the build's
python/env_step_rate). Usage: step_rate.py [episodes]"""
import sys
import time

import rcdpr
from rcdpr import experiments


def main(episodes):
    config = experiments.LoadExperimentConfig(experiments.ShippedPath("config/default.yaml"))
    env = rcdpr.gym.make_agent_env(config, "tau")
    env.action_space.seed(0)
    steps = 0
    start = time.perf_counter()
    for episode in range(episodes):
        env.reset(seed=episode)
        while True:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            steps += 1
            if terminated or truncated:
                break
    seconds = time.perf_counter() - start
    print(f"Python: {steps / seconds:.0f} steps/s ({steps} steps in {episodes} episodes, {seconds:.2f} s)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2000)
