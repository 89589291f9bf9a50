"""Context.Clone, Linearize and the LQR gains from Python, against closed forms and the original run."""
import math

import numpy as np
import pytest

from rcdpr import diagrams, systems

from integrator_configs import rk4_config


def damped_oscillator():
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(2.0, 8.0, 0.5))
    source = builder.AddSystem(systems.ConstantVectorSource(np.array([0.3])))
    builder.Connect(source, plant)
    return builder.Build("oscillator"), plant


def test_a_cloned_branch_continues_bit_for_bit_and_independently():
    diagram, plant = damped_oscillator()
    simulator = systems.Simulator(diagram, rk4_config(1e-3))
    context = simulator.get_mutable_context()
    diagram.GetMutableSubsystemContext(plant, context).SetContinuousState(np.array([1.0, 0.0]))
    simulator.Initialize()
    simulator.AdvanceTo(0.5)
    branch = systems.Simulator(diagram, context.Clone(), rk4_config(1e-3))
    branch.set_publish_at_initialization(False)
    assert branch.get_context().get_time() == 0.5
    branch.Initialize()
    simulator.AdvanceTo(1.5)
    branch.AdvanceTo(1.5)
    np.testing.assert_array_equal(branch.get_context().get_continuous_state(), context.get_continuous_state())
    before = np.array(context.get_continuous_state())
    branch.get_mutable_context().SetContinuousState(np.array([5.0, 5.0]))
    np.testing.assert_array_equal(context.get_continuous_state(), before)


def test_linearize_gives_the_mass_spring_damper_in_closed_form():
    m, k, c = 2.0, 8.0, 0.5
    plant = systems.MassSpringDamper(m, k, c)
    context = plant.CreateDefaultContext()
    context.SetContinuousState(np.array([0.1, -0.2]))
    plant.get_input_port(0).FixValue(context, np.array([0.7]))
    options = systems.LinearizeOptions()
    options.input_port, options.output_port = 0, 0
    linear = systems.Linearize(plant, context, options)
    np.testing.assert_allclose(linear.A, [[0.0, 1.0], [-k / m, -c / m]], atol=1e-7)
    np.testing.assert_allclose(linear.B, [[0.0], [1.0 / m]], atol=1e-7)
    np.testing.assert_allclose(linear.C, np.eye(2), atol=1e-7)
    np.testing.assert_allclose(linear.D, np.zeros((2, 1)), atol=1e-7)


def test_linearize_names_an_input_without_a_value():
    plant = systems.MassSpringDamper(1.0, 1.0, 0.0)
    options = systems.LinearizeOptions()
    options.input_port = 0
    with pytest.raises(ValueError, match="input port 'force'"):
        systems.Linearize(plant, plant.CreateDefaultContext(), options)


def test_lqr_of_the_double_integrator_in_closed_form():
    a, b = np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([[0.0], [1.0]])
    solution = systems.ContinuousLqr(a, b, np.eye(2), np.eye(1))
    r3 = math.sqrt(3.0)
    np.testing.assert_allclose(solution.S, [[r3, 1.0], [1.0, r3]], atol=1e-9)
    np.testing.assert_allclose(solution.K, [[1.0, r3]], atol=1e-9)
    # Discrete scalar: s = a^2 s - a^2 s^2 b^2 / (r + b^2 s) + q, with a = b = q = r = 1: s = (1 + sqrt 5) / 2.
    discrete = systems.DiscreteLqr(np.eye(1), np.eye(1), np.eye(1), np.eye(1))
    np.testing.assert_allclose(discrete.S, [[(1.0 + math.sqrt(5.0)) / 2.0]], atol=1e-12)
