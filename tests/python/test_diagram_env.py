"""Any diagram as an environment: a DiagramEnv built and hooked from Python, checked against the
same diagram simulated with the action fixed (RK4 at one step, so to the last bits)."""
import numpy as np
import pytest

from rcdpr import diagrams, gym, learning, systems


class NegativeSquare(systems.LeafSystem):
    """reward = -x^2 of the plant's position (a Python block)."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "reward")
        self.DeclareVectorInputPort("state", 2)
        self.DeclareVectorOutputPort("reward", 1, self.calc, systems.Prerequisites.Input(0))

    def calc(self, context, reward):
        reward[0] = -self.get_input_port(0).Eval(context)[0] ** 2


def spring_diagram():
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(1.0, 4.0, 0.4))
    reward = builder.AddSystem(NegativeSquare())
    builder.Connect(plant, reward)
    builder.ExportInput(plant.get_input_port(0), "action")
    builder.ExportOutput(plant.get_output_port(0), "observation")
    builder.ExportOutput(reward.get_output_port(0), "reward")
    return builder.Build("spring_env"), plant


def rk4():
    config = systems.IntegratorConfig()
    config.type = systems.IntegratorType.kRungeKutta4
    config.fixed_step_s = 1e-3
    return config


def make_env():
    diagram, plant = spring_diagram()

    def reset(diagram, context, seed):
        start = np.random.default_rng(seed).uniform(-1.0, 1.0)
        diagram.GetMutableSubsystemContext(plant, context).SetContinuousState(np.array([start, 0.0]))

    return learning.DiagramEnv(diagram, 0.1, rk4(), np.array([-1.0]), np.array([1.0]), reset,
                               lambda diagram, context: abs(context.get_continuous_state()[0]) > 5.0,
                               lambda diagram, context, steps: steps >= 10)


def test_diagram_env_steps_as_the_simulated_diagram():
    env = gym.Env(make_env())
    observation, _ = env.reset(seed=4)
    start = observation.copy()
    rewards, observations = [], []
    truncated = False
    while not truncated:
        observation, reward, terminated, truncated, _ = env.step(np.array([3.0]))  # clipped to 1
        assert not terminated
        observations.append(observation)
        rewards.append(reward)
    assert len(observations) == 10
    diagram, plant = spring_diagram()
    simulator = systems.Simulator(diagram, rk4())
    context = simulator.get_mutable_context()
    diagram.get_input_port(0).FixValue(context, np.array([1.0]))
    diagram.GetMutableSubsystemContext(plant, context).SetContinuousState(start)
    simulator.Initialize()
    for step, (observation, reward) in enumerate(zip(observations, rewards)):
        simulator.AdvanceTo(0.1 * (step + 1))
        expected = diagram.get_output_port(0).Eval(context)
        np.testing.assert_allclose(observation, expected, rtol=0, atol=1e-14)
        assert reward == -observation[0] ** 2


def test_a_diagram_without_reward_is_refused_and_stays_usable():
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(1.0, 4.0, 0.4))
    builder.ExportInput(plant.get_input_port(0), "action")
    builder.ExportOutput(plant.get_output_port(0), "observation")
    diagram = builder.Build("no_reward")
    with pytest.raises(ValueError, match="system 'no_reward' has no output port 'reward'"):
        learning.DiagramEnv(diagram, 0.1, rk4(), np.array([-1.0]), np.array([1.0]), lambda *a: None,
                            lambda *a: False, lambda *a: True)
    assert systems.Simulator(diagram).get_context().num_continuous_states() == 2
