"""Custom diagrams from Python: (1) the README's mass-spring-damper loop with a controller block
written in Python, (2) the rCDPR closed loop with a Python tension block (computed_torque.py) in
the C++ loop, against the C++ block on the same reference. Writes the loop's GraphViz drawing.
Usage: custom_diagram.py [out.dot]"""
import sys

import numpy as np

from computed_torque import PythonComputedTorque
from rcdpr import diagrams, experiments, systems


class PdController(systems.LeafSystem):
    """u = -kp x - kd x', sampled every period_s and held (a Python block with discrete state)."""

    def __init__(self, kp, kd, period_s):
        systems.LeafSystem.__init__(self, "pd")
        self.kp, self.kd = kp, kd
        self.DeclareVectorInputPort("state", 2)
        group = self.DeclareDiscreteState(1)
        self.DeclareVectorOutputPort("u", 1, self.output, systems.Prerequisites.DiscreteState())
        self.DeclarePeriodicDiscreteUpdate(period_s, 0.0, group, self.update)

    def output(self, context, u):
        u[:] = context.get_discrete_state(0)

    def update(self, context, u):
        x, v = self.get_input_port(0).Eval(context)
        u[0] = -self.kp * x - self.kd * v


def mass_spring_damper():
    builder = diagrams.DiagramBuilder()
    plant = builder.AddSystem(systems.MassSpringDamper(1.0, 4.0, 0.4))
    controller = builder.AddSystem(PdController(6.0, 3.0, 0.01))
    log = builder.AddSystem(systems.VectorLogSink(2, 0.5))
    builder.Connect(plant, controller)
    builder.Connect(controller, plant)
    builder.Connect(plant, log)
    diagram = builder.Build("pd_loop")
    simulator = systems.Simulator(diagram)
    diagram.GetMutableSubsystemContext(plant, simulator.get_mutable_context()).SetContinuousState(np.array([1.0, 0.0]))
    simulator.AdvanceTo(5.0)
    samples = log.GetLog(diagram.GetSubsystemContext(log, simulator.get_context()))
    for t, (x, v) in zip(samples.sample_times(), samples.data().T):
        print(f"  t = {t:3.1f} s   x = {x:+.4f} m   x' = {v:+.4f} m/s")


def rcdpr_loop(config, tension_block, seed):
    loop = diagrams.ClosedLoop(config, slider=systems.ConstantVectorSource(np.zeros(4)), tension=tension_block)
    simulator = systems.Simulator(loop.diagram(), config.simulation.integrator)
    loop.PrepareEpisode(simulator.get_mutable_context(), seed)
    simulator.Initialize()
    simulator.AdvanceTo(loop.GetDuration(simulator.get_context()))
    return loop, loop.GetMetrics(simulator.get_context())


def main(dot_path):
    print("mass-spring-damper with a Python PD block:")
    mass_spring_damper()
    config = experiments.LoadExperimentConfig(experiments.ShippedPath("config/default.yaml")).cdpr
    loop, python_metrics = rcdpr_loop(config, PythonComputedTorque(config), seed=1)
    cpp_block = systems.ComputedTorqueController(systems.CdprModel(config.robot), config.controller,
                                                 config.simulation.control_period_s)
    _, cpp_metrics = rcdpr_loop(config, cpp_block, seed=1)
    print("rCDPR closed loop, reference of seed 1, sliders at 0:")
    for name, value in python_metrics.named():
        print(f"  {name:26s} Python block {value:.6g}   C++ block {getattr(cpp_metrics, name):.6g}")
    if dot_path:
        with open(dot_path, "w") as dot:
            dot.write(loop.diagram().GetGraphvizString())
        print(f"wrote {dot_path} (dot -Tsvg {dot_path} > loop.svg)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "")
