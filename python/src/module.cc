// The extension module rcdpr._rcdpr: one submodule per library of the C++ layout. The package
// rcdpr (python/rcdpr/__init__.py) re-exports them as rcdpr.systems, rcdpr.diagrams, ...
#include <pybind11/pybind11.h>

#include "python/src/bindings.h"

namespace py = pybind11;

namespace {

// Before 0.2.0 the robot's classes were bound in the submodules of the libraries that held them
// (rcdpr.systems.CdprModel, rcdpr.diagrams.ClosedLoop, rcdpr.learning.CdprEnvironment); they stay
// reachable there, as the same objects as in rcdpr.cdpr, so that scripts written then still run.
void AliasFromCdpr(const py::module_& cdpr, py::module_& old_module, std::initializer_list<const char*> names) {
  for (const char* name : names) old_module.attr(name) = cdpr.attr(name);
}

}  // namespace

PYBIND11_MODULE(_rcdpr, m) {
  m.doc() = "rcdpr: the reconfigurable planar cable-driven parallel robot, its systems framework and learning";
  py::module_ systems = m.def_submodule("systems", "framework, analysis, primitives, configuration files");
  py::module_ diagrams = m.def_submodule("diagrams", "DiagramBuilder, Diagram");
  py::module_ learning = m.def_submodule("learning", "environments, trained actors");
  py::module_ cdpr = m.def_submodule("cdpr", "the robot: model, blocks, controllers, closed loop, its environment");
  py::module_ optim = m.def_submodule("optim", "the slider priors");
  py::module_ experiments = m.def_submodule("experiments", "the controller registry and runs");
  rcdpr::python::BindFramework(systems);
  rcdpr::python::BindAnalysis(systems);
  rcdpr::python::BindPrimitives(systems);
  rcdpr::python::BindDiagrams(diagrams);
  rcdpr::python::BindLearning(learning);
  rcdpr::python::BindCdpr(cdpr);
  rcdpr::python::BindCdprClosedLoop(cdpr);
  rcdpr::python::BindCdprLearning(cdpr);
  rcdpr::python::BindOptim(optim);
  rcdpr::python::BindExperiments(experiments);
  rcdpr::python::BindRobustness(experiments);
  AliasFromCdpr(cdpr, systems,
                {"CableMount", "CdprParameters", "SimulationConfig", "NoiseConfig", "TrajectoryConfig",
                 "ComputedTorqueGains", "CdprConfig", "LoadCdprConfig", "PoseQuality", "CdprModel", "TensionSolution",
                 "TensionDistribution", "CdprPlant", "SliderClamp", "MeasurementNoise", "BezierTrajectorySource",
                 "InputReplay", "ComputedTorqueController"});
  AliasFromCdpr(cdpr, diagrams, {"ClosedLoopOptions", "ClosedLoop", "EpisodeMetrics", "CalcEpisodeMetrics"});
  AliasFromCdpr(cdpr, learning, {"Agent", "ParseAgent", "AgentName", "EpisodeTracking", "CdprEnvironment"});
}
