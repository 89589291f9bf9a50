"""What a controller block written in Python costs per evaluation, against the same block in C++:
the closed loop of custom_diagram.py on `references` seeded references, once with
systems.ComputedTorqueController and once with computed_torque.PythonComputedTorque, each control
update's thread CPU time measured by the Simulator (Simulator.set_measure_update_time).
Usage: block_cost.py [references]"""
import sys

import numpy as np

from computed_torque import PythonComputedTorque
from rcdpr import diagrams, experiments, systems


def update_cost_us(config, make_block, references):
    calls, seconds = 0, 0.0
    for seed in range(1, references + 1):
        block = make_block()
        name = block.get_name()
        loop = diagrams.ClosedLoop(config, slider=systems.ConstantVectorSource(np.zeros(4)), tension=block)
        simulator = systems.Simulator(loop.diagram(), config.simulation.integrator)
        simulator.set_measure_update_time(True)
        loop.PrepareEpisode(simulator.get_mutable_context(), seed)
        simulator.Initialize()
        simulator.AdvanceTo(loop.GetDuration(simulator.get_context()))
        for system, n, cpu_s in simulator.GetUpdateTimings():
            if system == name:
                calls, seconds = calls + n, seconds + cpu_s
    return 1e6 * seconds / calls, calls


def main(references):
    config = experiments.LoadExperimentConfig(experiments.ShippedPath("config/default.yaml")).cdpr
    model = systems.CdprModel(config.robot)
    cpp_us, calls = update_cost_us(config, lambda: systems.ComputedTorqueController(
        model, config.controller, config.simulation.control_period_s), references)
    python_us, _ = update_cost_us(config, lambda: PythonComputedTorque(config), references)
    print(f"computed torque, one control update ({calls} updates on {references} references):")
    print(f"  C++ block     {cpp_us:8.2f} us")
    print(f"  Python block  {python_us:8.2f} us   ({python_us / cpp_us:.0f} x, {python_us - cpp_us:.1f} us more)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
