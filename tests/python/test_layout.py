"""The submodules follow the C++ libraries: the robot is in rcdpr.cdpr, and its names stay where
they were before 0.2.0 (the same objects), so that older scripts run unchanged."""
import rcdpr
from rcdpr import cdpr, diagrams, learning, systems


def test_the_robot_has_its_own_submodule():
    assert "cdpr" in rcdpr.__all__
    for name in ["CdprModel", "CdprPlant", "ComputedTorqueController", "LoadCdprConfig", "ClosedLoop",
                 "EpisodeMetrics", "CdprEnvironment", "Agent"]:
        assert hasattr(cdpr, name), name


def test_the_earlier_names_are_the_same_objects():
    for module, names in [(systems, ["CdprModel", "CdprConfig", "LoadCdprConfig", "SliderClamp",
                                     "TensionDistribution", "ComputedTorqueController"]),
                          (diagrams, ["ClosedLoop", "ClosedLoopOptions", "EpisodeMetrics", "CalcEpisodeMetrics"]),
                          (learning, ["Agent", "ParseAgent", "AgentName", "EpisodeTracking", "CdprEnvironment"])]:
        for name in names:
            assert getattr(module, name) is getattr(cdpr, name), f"{module.__name__}.{name}"


def test_the_framework_keeps_what_is_its_own():
    assert hasattr(systems, "ConfigError")
    assert hasattr(systems, "Simulator")
    assert hasattr(diagrams, "DiagramBuilder")
    assert not hasattr(cdpr, "DiagramBuilder")
