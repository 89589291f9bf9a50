"""The Gymnasium API over any rcdpr environment, without depending on the gymnasium package.

Env wraps an rcdpr.learning.Environment (a DiagramEnv, an rCDPR agent's environment from
rcdpr.experiments.MakeAgentEnvironment, the pendulum): reset(seed=...) -> (obs, info) and
step(action) -> (obs, reward, terminated, truncated, info), with the C++ environment's own
rewards, terminations and truncations. Box describes the spaces with bounds as arrays.
"""
import numbers

import numpy as np


class Box:
    """A box space: low <= x <= high element-wise (float64 arrays of one shape)."""

    def __init__(self, low, high, dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        if self.low.shape != self.high.shape:
            raise ValueError(f"Box: low has shape {self.low.shape}, high {self.high.shape}")
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)
        self._bounded = bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))
        self._range = self.high - self.low if self._bounded else None
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """A uniform sample (bounded boxes only)."""
        if not self._bounded:
            raise ValueError("Box.sample: the box is unbounded")
        return (self.low + self._range * self._rng.random(self.shape)).astype(self.dtype, copy=False)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


class Env:
    """An rcdpr.learning.Environment with the Gymnasium API.

    reset(seed=s) starts the C++ environment's episode of seed s, exactly as the C++ trainer's
    Reset(s); reset() without a seed starts the episode of the seed after the last one (the first
    from the operating system's entropy). `environment` is kept alive by this object; `owner`
    (optional) is any object that must live as long, e.g. the rcdpr.learning.CdprEnvironment
    that holds it.
    """

    metadata = {"render_modes": []}

    def __init__(self, environment, owner=None):
        self.environment = environment
        self._owner = owner
        self.observation_space = Box(np.full(environment.observation_size(), -np.inf),
                                     np.full(environment.observation_size(), np.inf))
        self.action_space = Box(environment.action_low(), environment.action_high())
        self._next_seed = int(np.random.default_rng().integers(0, 2**63))

    def reset(self, *, seed=None, options=None):
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, numbers.Integral)
                                 or not 0 <= int(seed) < 2**64):
            raise ValueError(f"reset: seed must be None or an integer in [0, 2**64), got {seed!r}")
        episode_seed = self._next_seed if seed is None else int(seed)
        self._next_seed = (episode_seed + 1) % 2**64
        observation = self.environment.Reset(episode_seed)
        return observation, {"episode_seed": episode_seed}

    def step(self, action):
        observation, reward, terminated, truncated = self.environment.Step(np.asarray(action, dtype=np.float64))
        return observation, reward, terminated, truncated, {}

    def close(self):
        pass


def make_agent_env(config, agent, slider_policy=""):
    """The rCDPR learning environment of `agent` ('tau', 'end-to-end', 'slider', 'tension'), as
    `rcdpr train` trains it, with the Gymnasium API; `config` is an ExperimentConfig."""
    from rcdpr import experiments
    environment = experiments.MakeAgentEnvironment(config, agent, slider_policy)
    return Env(environment.env, owner=environment)
