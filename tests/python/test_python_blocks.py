"""Blocks written in Python: ports, continuous and discrete state, periodic updates, publishes,
and a Python controller inside the C++ closed loop, checked against the same block in C++."""
import numpy as np
import pytest

from computed_torque import PythonComputedTorque  # examples/python (conftest.py)
from rcdpr import diagrams, systems


class Integrator(systems.LeafSystem):
    """x' = u, y = x: continuous state written in Python."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "integrator")
        self.DeclareVectorInputPort("u", 1)
        self.DeclareContinuousState(1)
        self.DeclareVectorOutputPort("y", 1, self.output, systems.Prerequisites.ContinuousState())

    def output(self, context, y):
        y[:] = context.get_continuous_state()

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives[:] = self.get_input_port(0).Eval(context)


class Counter(systems.LeafSystem):
    """A discrete counter updated every 10 ms, with a publish that records the times it saw."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "counter")
        group = self.DeclareDiscreteState(np.zeros(1))
        self.DeclareVectorOutputPort("count", 1, self.output, systems.Prerequisites.DiscreteState())
        self.DeclarePeriodicDiscreteUpdate(0.01, 0.0, group, self.update)
        self.published = []
        self.DeclarePeriodicPublish(0.1, 0.0, lambda context: self.published.append(context.get_time()))

    def output(self, context, y):
        y[:] = context.get_discrete_state(0)

    def update(self, context, next_state):
        next_state[0] += 1.0


def test_python_continuous_state_integrates_a_ramp():
    builder = diagrams.DiagramBuilder()
    source = builder.AddSystem(systems.ConstantVectorSource(np.array([2.0])))
    integrator = builder.AddSystem(Integrator())
    builder.Connect(source, integrator)
    diagram = builder.Build()
    simulator = systems.Simulator(diagram)
    simulator.AdvanceTo(1.5)
    np.testing.assert_allclose(simulator.get_context().get_continuous_state(), [3.0], rtol=1e-9)


def test_python_discrete_updates_and_publishes_follow_the_event_semantics():
    counter = Counter()
    simulator = systems.Simulator(counter)
    simulator.AdvanceTo(1.0)
    # Updates in [0, 1): 100 of them; publishes at the ends of steps, 0, 0.1, ..., 1.0 included.
    np.testing.assert_array_equal(simulator.get_context().get_discrete_state(0), [100.0])
    np.testing.assert_allclose(counter.published, np.arange(11) * 0.1, atol=1e-12)


def test_python_exceptions_pass_through_the_simulator():
    class Broken(systems.LeafSystem):
        def __init__(self):
            systems.LeafSystem.__init__(self, "broken")
            self.DeclarePeriodicDiscreteUpdate(0.1, 0.0, self.DeclareDiscreteState(1), self.update)

        def update(self, context, next_state):
            raise KeyError("from the Python block")

    with pytest.raises(KeyError, match="from the Python block"):
        systems.Simulator(Broken()).AdvanceTo(1.0)


def test_declare_is_for_python_blocks():
    with pytest.raises(RuntimeError, match="is a C\\+\\+ block"):
        systems.Gain(1.0, 1).DeclareDiscreteState(1)


def run_loop(config, tension_block, seed):
    loop = diagrams.ClosedLoop(config, slider=systems.ConstantVectorSource(np.zeros(4)), tension=tension_block)
    simulator = systems.Simulator(loop.diagram(), config.simulation.integrator)
    loop.PrepareEpisode(simulator.get_mutable_context(), seed)
    simulator.Initialize()
    simulator.AdvanceTo(loop.GetDuration(simulator.get_context()))
    return loop.GetLog(simulator.get_context()), loop.GetMetrics(simulator.get_context())


def test_python_controller_in_the_cpp_closed_loop_matches_the_cpp_block(experiment_config):
    config = experiment_config.cdpr
    cpp_log, cpp_metrics = run_loop(
        config, systems.ComputedTorqueController(systems.CdprModel(config.robot), config.controller,
                                                 config.simulation.control_period_s), seed=3)
    py_log, py_metrics = run_loop(config, PythonComputedTorque(config), seed=3)
    assert cpp_metrics.rmse_mm < 2.0  # it tracks (the C++ tests pin computed torque at < 1 mm with noise)
    for column in ("x", "y", "phi", "tau1", "tau4"):
        np.testing.assert_allclose(py_log[column], cpp_log[column], rtol=0, atol=1e-12, err_msg=column)
    assert py_metrics.rmse_mm == pytest.approx(cpp_metrics.rmse_mm, abs=1e-9)
