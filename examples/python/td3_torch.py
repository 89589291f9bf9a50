"""TD3 in PyTorch on a C++ environment through rcdpr.gym: Gym's Pendulum-v1 (learning.PendulumEnv)
with the settings of the C++ known-answer check, examples/pendulum_td3.cc (64-64 ReLU networks,
Adam 3e-4, discount 0.99, tau 0.005, policy noise 0.2 and clip 0.5 of the action range, policy
delay 2, exploration noise 0.1, batch 256, 1,000 warm-up steps, one update per step, 10
noise-free evaluation episodes every 5,000 steps), one CPU thread. Prints the evaluations and
the environment steps per second of the whole training, to compare with `pendulum_td3 --seeds 0`.
With environment "tau" it trains on the rCDPR's A_tau MDP instead (rcdpr.gym.make_agent_env with
the shipped configuration, as `rcdpr train --agent tau` builds it; the evaluation references are
the held-out seeds 1000000..), with the same settings: a demonstration, not Table I's.
Usage: td3_torch.py [steps] [seed] [pendulum|tau]   (needs python3-torch)"""
import copy
import sys
import time

import numpy as np
import torch
from torch import nn

import rcdpr
from rcdpr import experiments, learning


def mlp(inputs, outputs, output_activation=None):
    layers = [nn.Linear(inputs, 64), nn.ReLU(), nn.Linear(64, 64), nn.ReLU(), nn.Linear(64, outputs)]
    return nn.Sequential(*layers, *([output_activation] if output_activation else []))


class Td3:
    def __init__(self, observation_size, low, high, batch=256):
        self.center = torch.tensor((high + low) / 2, dtype=torch.float32)
        self.half_range = torch.tensor((high - low) / 2, dtype=torch.float32)
        action_size = len(low)
        self.actor = mlp(observation_size, action_size, nn.Tanh())
        self.critics = [mlp(observation_size + action_size, 1) for _ in range(2)]
        self.actor_target = copy.deepcopy(self.actor)
        self.critic_targets = [copy.deepcopy(critic) for critic in self.critics]
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=3e-4)
        self.critic_optimizer = torch.optim.Adam([p for c in self.critics for p in c.parameters()], lr=3e-4)
        self.batch, self.updates = batch, 0

    def act(self, observation):
        with torch.no_grad():
            tanh = self.actor(torch.as_tensor(observation, dtype=torch.float32))
        return (self.center + self.half_range * tanh).numpy().astype(np.float64)

    def update(self, buffer):
        s, a, r, s2, not_done = buffer.sample(self.batch)
        with torch.no_grad():
            noise = (0.2 * torch.randn_like(a)).clamp(-0.5, 0.5)
            next_tanh = (self.actor_target(s2) + noise).clamp(-1.0, 1.0)
            q_in = torch.cat([s2, next_tanh], 1)
            target = r + 0.99 * not_done * torch.min(*(critic(q_in) for critic in self.critic_targets))
        q_in = torch.cat([s, a], 1)
        critic_loss = sum(((critic(q_in) - target) ** 2).mean() for critic in self.critics)
        self.critic_optimizer.zero_grad()
        critic_loss.backward()
        self.critic_optimizer.step()
        self.updates += 1
        if self.updates % 2 == 0:
            actor_loss = -self.critics[0](torch.cat([s, self.actor(s)], 1)).mean()
            self.actor_optimizer.zero_grad()
            actor_loss.backward()
            self.actor_optimizer.step()
            with torch.no_grad():
                pairs = [(self.actor, self.actor_target)] + list(zip(self.critics, self.critic_targets))
                for online, target_net in pairs:
                    for p, t in zip(online.parameters(), target_net.parameters()):
                        t.mul_(0.995).add_(0.005 * p)


class Buffer:
    """Transitions with actions stored in tanh units (the actor's output space)."""

    def __init__(self, observation_size, action_size, capacity):
        self.s = torch.zeros(capacity, observation_size)
        self.a = torch.zeros(capacity, action_size)
        self.r = torch.zeros(capacity, 1)
        self.s2 = torch.zeros(capacity, observation_size)
        self.not_done = torch.zeros(capacity, 1)
        self.size, self.next, self.capacity = 0, 0, capacity

    def add(self, s, a, r, s2, terminated):
        i = self.next
        self.s[i], self.a[i], self.s2[i] = torch.as_tensor(s), torch.as_tensor(a), torch.as_tensor(s2)
        self.r[i], self.not_done[i] = r, 0.0 if terminated else 1.0
        self.next, self.size = (i + 1) % self.capacity, min(self.size + 1, self.capacity)

    def sample(self, n):
        i = torch.randint(0, self.size, (n,))
        return self.s[i], self.a[i], self.r[i], self.s2[i], self.not_done[i]


def evaluate(env, agent, episodes=10):
    returns = []
    for episode in range(episodes):
        observation, _ = env.reset(seed=1_000_000 + episode)
        total, done = 0.0, False
        while not done:
            observation, reward, terminated, truncated, _ = env.step(agent.act(observation))
            total += reward
            done = terminated or truncated
        returns.append(total)
    return float(np.mean(returns))


def make_env(name):
    if name == "pendulum":
        return rcdpr.gym.Env(learning.PendulumEnv())
    if name == "tau":
        config = experiments.LoadExperimentConfig(experiments.ShippedPath("config/default.yaml"))
        return rcdpr.gym.make_agent_env(config, "tau")
    raise SystemExit(f"td3_torch.py: unknown environment '{name}' (expected pendulum or tau)")


def main(steps, seed, env_name):
    torch.set_num_threads(1)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    env = make_env(env_name)
    evaluation_env = make_env(env_name)
    low, high = env.action_space.low, env.action_space.high
    agent = Td3(env.observation_space.shape[0], low, high)
    buffer = Buffer(env.observation_space.shape[0], len(low), steps)
    observation, _ = env.reset(seed=seed)
    start, evaluation_time = time.perf_counter(), 0.0
    for step in range(1, steps + 1):
        if step <= 1000:
            action = rng.uniform(low, high)
        else:
            action = np.clip(agent.act(observation) + rng.normal(0.0, 0.1 * (high - low) / 2), low, high)
        next_observation, reward, terminated, truncated, _ = env.step(action)
        buffer.add(observation, (action - (high + low) / 2) / ((high - low) / 2), reward, next_observation, terminated)
        observation = next_observation if not (terminated or truncated) else env.reset()[0]
        if step > 1000:
            agent.update(buffer)
        if step % 5000 == 0:
            begin = time.perf_counter()
            print(f"step {step:6d}: mean evaluation return {evaluate(evaluation_env, agent):8.1f}", flush=True)
            evaluation_time += time.perf_counter() - begin
    seconds = time.perf_counter() - start - evaluation_time
    print(f"PyTorch TD3: {steps / seconds:.0f} environment steps/s ({steps} steps, {seconds:.1f} s without evaluations)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20000, int(sys.argv[2]) if len(sys.argv) > 2 else 0,
         sys.argv[3] if len(sys.argv) > 3 else "pendulum")
