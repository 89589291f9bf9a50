"""rcdpr from Python: the systems framework, the rCDPR, its learning environments and policies.

Submodules follow the C++ layout: rcdpr.systems (framework, simulator, primitives, configuration
files), rcdpr.diagrams (DiagramBuilder, Diagram), rcdpr.learning (environments, trained actors),
rcdpr.cdpr (the robot: model, blocks, controllers, ClosedLoop, EpisodeMetrics, an agent's
environment), rcdpr.optim (slider priors), rcdpr.experiments (the controller registry, simulate's
runs) and rcdpr.gym (the Gymnasium API over any environment). The robot's names are also reachable
where they were before 0.2.0 (rcdpr.systems.CdprModel is rcdpr.cdpr.CdprModel).
"""
import sys as _sys

from rcdpr._rcdpr import cdpr, diagrams, experiments, learning, optim, systems

for _name, _module in [("systems", systems), ("diagrams", diagrams), ("learning", learning),
                       ("cdpr", cdpr), ("optim", optim), ("experiments", experiments)]:
    _sys.modules[__name__ + "." + _name] = _module

from rcdpr import gym  # noqa: E402  (needs the submodules above)

__all__ = ["systems", "diagrams", "learning", "cdpr", "optim", "experiments", "gym"]
