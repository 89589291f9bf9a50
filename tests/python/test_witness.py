"""Witness functions declared by Python blocks: crossings located against closed forms with CVODE
and RK4, discrete updates at a crossing, initialization updates, and the declaration errors."""
import math

import numpy as np
import pytest

from rcdpr import systems

from integrator_configs import rk4_config, cvode_config

GRAVITY = 9.81


class FallingMass(systems.LeafSystem):
    """x'' = -g from rest at `height`; a negative-going witness x publishes the time it hit 0."""

    def __init__(self, height):
        systems.LeafSystem.__init__(self, "falling_mass")
        self.DeclareContinuousState(np.array([height, 0.0]))
        self.hits = []
        self.DeclareWitnessFunction("ground", systems.WitnessDirection.kNegativeGoing, self.height,
                                    publish=self.hit)

    def height(self, context):
        return context.get_continuous_state()[0]

    def hit(self, context):
        self.hits.append(context.get_time())

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives[:] = [context.get_continuous_state()[1], -GRAVITY]


class Thermostat(systems.LeafSystem):
    """x' = -x + 3 m; the heater m (discrete group 0) goes off at x = 1.2 and on at x = 0.8. The
    initialization update switches it on from the start state, whatever the declared default."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "thermostat")
        self.DeclareContinuousState(np.array([1.0]))
        mode = self.DeclareDiscreteState(np.zeros(1))
        self.DeclareInitializationDiscreteUpdate(mode, self.start_heating)
        self.DeclareWitnessFunction("too_hot", systems.WitnessDirection.kPositiveGoing,
                                    lambda context: context.get_continuous_state()[0] - 1.2,
                                    group=mode, update=self.switch(0.0))
        self.DeclareWitnessFunction("too_cold", systems.WitnessDirection.kNegativeGoing,
                                    lambda context: context.get_continuous_state()[0] - 0.8,
                                    group=mode, update=self.switch(1.0))
        self.switch_times = []

    def start_heating(self, context, next_state):
        next_state[0] = 1.0 if context.get_continuous_state()[0] < 1.2 else 0.0

    def switch(self, heater):
        def update(context, next_state):
            next_state[0] = heater
            self.switch_times.append(context.get_time())
        return update

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives[:] = -context.get_continuous_state() + 3.0 * context.get_discrete_state(0)


@pytest.mark.parametrize("config, bound_s", [(cvode_config(), 1e-8), (rk4_config(1e-3), 1e-9)],
                         ids=["cvode", "rk4"])
def test_a_falling_mass_hits_the_ground_at_the_closed_form_time(config, bound_s):
    mass = FallingMass(2.0)
    simulator = systems.Simulator(mass, config)
    simulator.AdvanceTo(1.0)
    assert len(mass.hits) == 1
    assert abs(mass.hits[0] - math.sqrt(2.0 * 2.0 / GRAVITY)) < bound_s
    assert simulator.get_statistics().witness_events == 1


@pytest.mark.parametrize("config", [cvode_config(), rk4_config(1e-3)], ids=["cvode", "rk4"])
def test_a_thermostat_switches_at_the_exponential_crossings(config):
    thermostat = Thermostat()
    simulator = systems.Simulator(thermostat, config)
    simulator.AdvanceTo(3.0)
    # Heating from 1.0 towards 3: x = 3 - 2 e^-t reaches 1.2 at ln(2 / 1.8); cooling from 1.2,
    # x = 1.2 e^-t reaches 0.8 after ln(1.5); heating from 0.8 reaches 1.2 after ln(2.2 / 1.8).
    heat_up, cool_down = math.log(2.2 / 1.8), math.log(1.5)
    expected = np.cumsum([math.log(2.0 / 1.8)] + [cool_down, heat_up] * 10)
    expected = expected[expected < 3.0]
    np.testing.assert_allclose(thermostat.switch_times[:len(expected)], expected, atol=1e-7)
    assert len(thermostat.switch_times) == len(expected)


def test_a_witness_needs_exactly_one_action():
    class TwoActions(systems.LeafSystem):
        def __init__(self, **actions):
            systems.LeafSystem.__init__(self, "two_actions")
            self.DeclareDiscreteState(1)
            self.DeclareWitnessFunction("w", systems.WitnessDirection.kCrossesZero, lambda context: 1.0, **actions)

    with pytest.raises(ValueError, match="witness 'w' of system 'two_actions' needs exactly one action"):
        TwoActions()
    with pytest.raises(ValueError, match="needs exactly one action"):
        TwoActions(publish=lambda context: None, group=0, update=lambda context, next_state: None)
    with pytest.raises((ValueError, IndexError), match="group"):
        TwoActions(group=3, update=lambda context, next_state: None)
