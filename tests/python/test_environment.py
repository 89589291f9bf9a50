"""The rCDPR agents' environments with the Gymnasium API, and trained actors called on NumPy
observations: a rollout of the shipped A_tau from Python follows the C++ closed loop of pi1."""
import numpy as np
import pytest

from rcdpr import experiments, gym, learning


@pytest.fixture
def tau_env(experiment_config):
    return gym.make_agent_env(experiment_config, "tau")


def rollout(env, policy, seed):
    observation, info = env.reset(seed=seed)
    assert info["episode_seed"] == seed
    rewards, observations = [], [observation]
    while True:
        observation, reward, terminated, truncated, info = env.step(policy(observation))
        rewards.append(reward)
        observations.append(observation)
        if terminated or truncated:
            return np.array(observations), np.array(rewards), terminated, truncated


def test_spaces_are_the_agents_bounds(tau_env, experiment_config):
    robot = experiment_config.cdpr.robot
    np.testing.assert_array_equal(tau_env.action_space.low, np.full(4, robot.tension_min_n))
    np.testing.assert_array_equal(tau_env.action_space.high, np.full(4, robot.tension_max_n))
    assert tau_env.observation_space.shape == (22,)  # eq. (7)
    observation, _ = tau_env.reset(seed=3)
    assert observation.shape == tau_env.observation_space.shape and np.all(np.isfinite(observation))
    assert tau_env.action_space.contains(tau_env.action_space.sample())


@pytest.mark.parametrize("agent, action_size", [("end-to-end", 8), ("slider", 4), ("tension", 4)])
def test_every_agents_environment_runs_an_episode(agent, action_size, experiment_config):
    env = gym.make_agent_env(experiment_config, agent)
    assert env.action_space.shape == (action_size,)
    assert np.all(env.action_space.low < env.action_space.high)
    _, rewards, terminated, truncated = rollout(env, lambda observation: env.action_space.sample(), seed=2)
    assert terminated or truncated
    assert np.all(np.isfinite(rewards)) and np.all(rewards <= 0.0)  # eqs. (8), (10), (11) are costs


def test_episodes_are_determined_by_their_seed(tau_env):
    sampler = np.random.default_rng(7)
    actions = [sampler.uniform(0.5, 2.0, 4) for _ in range(200)]
    runs = []
    for _ in range(2):
        queue = iter(actions)
        runs.append(rollout(tau_env, lambda observation: next(queue), seed=11))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    first, _ = tau_env.reset()
    second, _ = tau_env.reset()
    assert not np.array_equal(first, second)  # unseeded resets draw new episodes


def test_a_seed_that_is_not_an_integer_and_a_non_finite_action_are_refused(tau_env):
    # D14: reset(seed=1.5) ran seed 1; D13: a NaN action became an integrator error that poisoned
    # every later step. Both are refused, and the episode goes on as if they had not been asked.
    for seed in (1.5, -1, 2**64, True, "3"):
        with pytest.raises(ValueError, match=r"reset: seed must be None or an integer in \[0, 2\*\*64\)"):
            tau_env.reset(seed=seed)
    tau_env.reset(seed=np.uint64(5))
    action = np.full(4, 1.0)
    first, *_ = tau_env.step(action)
    with pytest.raises(ValueError, match="action entry 2 is nan"):
        tau_env.step(np.array([1.0, 1.0, np.nan, 1.0]))
    tau_env.reset(seed=5)
    again, *_ = tau_env.step(action)
    np.testing.assert_array_equal(first, again)
    tau_env.step(action)  # the refused action left the episode running


def test_a_failed_episode_terminates_and_pays_for_the_steps_it_left(tau_env, experiment_config):
    # Pulling hard to one corner throws the platform off its reference within a few steps.
    _, rewards, terminated, truncated = rollout(tau_env, lambda observation: np.array([2.0, 0.5, 0.5, 2.0]), seed=1)
    tracking = tau_env._owner.tracking()
    assert terminated and not truncated and tracking.steps == len(rewards) < tracking.reference_steps
    left = tracking.reference_steps - tracking.steps
    per_step = experiment_config.learning.termination_reward_per_step
    assert left * per_step - 100.0 < rewards[-1] < left * per_step
    assert np.all(rewards[:-1] > -100.0)


def test_shipped_actor_from_python_follows_the_cpp_closed_loop_of_pi1(experiment_config):
    actor = learning.ActorPolicy.Load(experiments.ShippedPath("policies/seed-0/tau.policy"))
    assert actor.metadata()["agent"] == "tau" and actor.observation_size() == 22 and actor.action_size() == 4
    environment = experiments.MakeAgentEnvironment(experiment_config, "tau")
    env = environment.env
    plant = env.diagram().GetSubsystemByName("closed_loop").GetSubsystemByName("plant")
    plant_context = env.diagram().GetSubsystemContext(plant, env.context())
    observation = env.Reset(1)
    poses = []
    while True:
        observation, _, terminated, truncated = env.Step(actor.CalcAction(observation))
        poses.append(np.array(plant.GetOutputPort("pose").Eval(plant_context)))
        if terminated or truncated:
            break
    assert truncated and not terminated
    episode = experiments.ControllerEpisode(experiments.BuiltInControllers(), "pi1", experiment_config, seed=1)
    episode.Run()
    log = episode.log()
    period = experiment_config.cdpr.simulation.control_period_s
    rows = [int(round((k + 1) * period / experiment_config.cdpr.simulation.log_period_s)) for k in range(len(poses))]
    rows = [row for row in rows if row < len(log["time"])]
    logged = np.stack([log["x"], log["y"], log["phi"]], axis=1)[rows]
    # The same reference, noise and actor; the observation is normalised in double here and in
    # float in the PolicyBlock, hence not bit for bit.
    np.testing.assert_allclose(np.array(poses)[:len(rows)], logged, rtol=0, atol=1e-5)
    assert environment.tracking().RmseMm() < 5.0


def test_actor_rejects_a_wrong_observation():
    actor = learning.ActorPolicy.Load(experiments.ShippedPath("policies/seed-0/tau.policy"))
    with pytest.raises(ValueError, match="expected an observation of size 22, got 3"):
        actor.CalcAction(np.zeros(3))
    with pytest.raises(RuntimeError, match="no-such.policy"):
        learning.ActorPolicy.Load("no-such.policy")


def test_pendulum_env_with_the_gymnasium_api():
    env = gym.Env(learning.PendulumEnv())
    observation, _ = env.reset(seed=0)
    assert observation.shape == (3,) and env.action_space.shape == (1,)
    steps = 0
    while True:
        observation, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        steps += 1
        assert reward <= 0.0
        if terminated or truncated:
            break
    assert truncated and steps == 200  # Pendulum-v1's time limit
