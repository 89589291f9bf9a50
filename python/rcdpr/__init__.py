"""rcdpr from Python: the systems framework, the rCDPR, its learning environments and policies.

Submodules follow the C++ layout: rcdpr.systems (framework, simulator, primitives, rCDPR blocks,
configuration), rcdpr.diagrams (DiagramBuilder, ClosedLoop, EpisodeMetrics), rcdpr.optim (slider
priors), rcdpr.learning (environments, trained actors), rcdpr.experiments (the controller
registry, simulate's runs) and rcdpr.gym (the Gymnasium API over any environment).
"""
import sys as _sys

from rcdpr._rcdpr import diagrams, experiments, learning, optim, systems

for _name, _module in [("systems", systems), ("diagrams", diagrams), ("optim", optim),
                       ("learning", learning), ("experiments", experiments)]:
    _sys.modules[__name__ + "." + _name] = _module

from rcdpr import gym  # noqa: E402  (needs the submodules above)

__all__ = ["systems", "diagrams", "optim", "learning", "experiments", "gym"]
