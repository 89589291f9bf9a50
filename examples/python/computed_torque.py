"""A controller block written in Python: the model-based tension block of pi0
(systems.ComputedTorqueController) re-written as an rcdpr.systems.LeafSystem,
    w = M (x_d'' + Kp (x_d - x) + Kd (x_d' - x')) + D x',
tensions by the C++ TensionDistribution on P(x, l_s), every control period, held. Its ports are
named as the closed loop's signals, so diagrams.ClosedLoop wires it by name into its tension slot.
Used by custom_diagram.py and block_cost.py."""
import numpy as np

from rcdpr import systems


class PythonComputedTorque(systems.LeafSystem):
    INPUTS = ("desired_pose", "desired_velocity", "desired_acceleration", "measured_pose", "measured_velocity")

    def __init__(self, config, name="python_computed_torque"):
        """`config`: an rcdpr.systems.CdprConfig (robot, controller gains, control period)."""
        systems.LeafSystem.__init__(self, name)
        self.model = systems.CdprModel(config.robot)
        self.distribution = systems.TensionDistribution(self.model)
        self.kp = config.controller.position_gain_per_s2
        self.kd = config.controller.velocity_gain_per_s
        self.mass = self.model.mass_matrix()
        self.damping = self.model.damping_matrix()
        self.ports = [self.DeclareVectorInputPort(name, 3) for name in self.INPUTS]
        self.ports.append(self.DeclareVectorInputPort("realized_sliders", 4))
        # State: the held tensions, then the count of steps whose wrench had no feasible tensions.
        group = self.DeclareDiscreteState(np.append(np.full(4, config.robot.tension_min_n), 0.0))
        self.DeclareVectorOutputPort("tension_command", 4, self.output, systems.Prerequisites.DiscreteState())
        self.DeclarePeriodicDiscreteUpdate(config.simulation.control_period_s, 0.0, group, self.update)

    def output(self, context, tensions):
        tensions[:] = context.get_discrete_state(0)[:4]

    def update(self, context, state):
        desired_pose, desired_velocity, desired_acceleration, pose, velocity, sliders = (
            port.Eval(context) for port in self.ports)
        acceleration = (desired_acceleration + self.kp * (desired_pose - pose)
                        + self.kd * (desired_velocity - velocity))
        wrench = self.mass @ acceleration + self.damping @ velocity
        solution = self.distribution.Solve(self.model.CalcPullingMap(pose, sliders), wrench)
        state[:4] = solution.tensions_n
        if not solution.feasible:
            state[4] += 1.0
