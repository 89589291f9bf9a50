"""The framework from Python: builder, primitives, contexts, simulators, GraphViz, errors."""
import math

import numpy as np
import pytest

from rcdpr import diagrams, systems

from integrator_configs import rk4_config, cvode_config


def oscillator():
    """Undamped, unforced mass-spring: x(t) = cos(w t), w = sqrt(k / m) = 2 rad/s."""
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(1.0, 4.0, 0.0))
    source = builder.AddSystem(systems.ConstantVectorSource(np.zeros(1)))
    builder.Connect(source, plant)
    return builder.Build("oscillator"), plant


@pytest.mark.parametrize("config", [cvode_config(), rk4_config(1e-3)], ids=["cvode", "rk4"])
def test_oscillator_matches_closed_form(config):
    diagram, plant = oscillator()
    simulator = systems.Simulator(diagram, config)
    context = simulator.get_mutable_context()
    diagram.GetMutableSubsystemContext(plant, context).SetContinuousState(np.array([1.0, 0.0]))
    simulator.Initialize()
    simulator.AdvanceTo(1.5)
    assert context.get_time() == 1.5
    np.testing.assert_allclose(context.get_continuous_state(), [math.cos(3.0), -2.0 * math.sin(3.0)], atol=1e-8)


def test_readme_loop_logs_51_samples_every_period():
    # The C++ README's loop: u = -3 x held every 10 ms, |.| logged every 0.1 s for 5 s.
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(1.0, 4.0, 0.4))
    split = builder.AddSystem(systems.Demultiplexer([1, 1]))
    feedback = builder.AddSystem(systems.Gain(-3.0, 1))
    hold = builder.AddSystem(systems.ZeroOrderHold(0.01, 1))
    log = builder.AddSystem(systems.VectorLogSink(2, 0.1))
    builder.Connect(plant, split)
    builder.Connect(split.get_output_port(0), feedback.get_input_port(0))
    builder.Connect(feedback, hold)
    builder.Connect(hold, plant)
    builder.Connect(plant, log)
    diagram = builder.Build("my_loop")
    simulator = systems.Simulator(diagram)
    diagram.GetMutableSubsystemContext(plant, simulator.get_mutable_context()).SetContinuousState(np.array([1.0, 0.0]))
    simulator.AdvanceTo(5.0)
    samples = log.GetLog(diagram.GetSubsystemContext(log, simulator.get_context()))
    assert samples.num_samples() == 51
    np.testing.assert_allclose(samples.sample_times(), np.arange(51) * 0.1, atol=1e-12)
    assert samples.data().shape == (2, 51)
    np.testing.assert_array_equal(samples.data()[:, 0], [1.0, 0.0])


def test_context_fixed_inputs_state_and_outputs():
    gain = systems.Gain(np.array([2.0, -3.0]))
    context = gain.CreateDefaultContext()
    gain.get_input_port(0).FixValue(context, np.array([1.5, 2.0]))
    np.testing.assert_array_equal(gain.get_output_port(0).Eval(context), [3.0, -6.0])
    gain.get_input_port(0).FixValue(context, np.array([1.0, 1.0]))  # invalidates the cached output
    np.testing.assert_array_equal(gain.get_output_port(0).Eval(context), [2.0, -3.0])
    hold = systems.ZeroOrderHold(0.1, np.array([4.0, 5.0]))
    hold_context = hold.CreateDefaultContext()
    np.testing.assert_array_equal(hold_context.get_discrete_state(0), [4.0, 5.0])
    hold_context.SetDiscreteState(0, np.array([7.0, 8.0]))
    np.testing.assert_array_equal(hold.get_output_port(0).Eval(hold_context), [7.0, 8.0])
    hold_context.SetTime(0.25)
    assert hold_context.get_time() == 0.25
    with pytest.raises(ValueError):
        hold_context.get_discrete_state(0)[0] = 1.0  # read-only views: change state through Set*


def test_wiring_errors_list_every_problem_with_the_cpp_message():
    builder = diagrams.DiagramBuilder()
    a = builder.AddSystem(systems.PassThrough(3))
    b = builder.AddSystem(systems.Gain(1.0, 4))
    a.set_name("same")
    b.set_name("same")
    builder.Connect(a.get_output_port(0), b.get_input_port(0))
    with pytest.raises(RuntimeError) as error:
        builder.Build()
    message = str(error.value)
    assert "duplicate" in message
    assert "mismatched sizes connecting output port 'y' (size 3) of system 'same' to input port 'u' (size 4)" in message


def test_unconnected_input_names_the_port():
    context = systems.Gain(1.0, 2).CreateDefaultContext()
    with pytest.raises(RuntimeError, match="input port 'u'"):
        context.get_system().get_output_port(0).Eval(context)


def test_graphviz_draws_every_subsystem():
    diagram, _ = oscillator()
    dot = diagram.GetGraphvizString()
    assert dot.startswith("digraph")
    assert "mass_spring_damper" in dot and "constant" in dot


def test_a_system_is_added_once():
    gain = systems.Gain(1.0, 1)
    diagrams.DiagramBuilder().AddSystem(gain)
    with pytest.raises(RuntimeError, match="owned by C\\+\\+ already"):
        diagrams.DiagramBuilder().AddSystem(gain)


def test_simulator_takes_a_context_and_counts_events():
    hold = systems.ZeroOrderHold(0.01, 1)
    context = hold.CreateDefaultContext()
    hold.get_input_port(0).FixValue(context, np.array([2.0]))
    simulator = systems.Simulator(hold, context, rk4_config(1e-3))
    simulator.AdvanceTo(1.0)
    assert simulator.get_statistics().discrete_updates == 100
    assert simulator.get_context() is context
    np.testing.assert_array_equal(context.get_discrete_state(0), [2.0])
