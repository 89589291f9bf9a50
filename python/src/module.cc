// The extension module rcdpr._rcdpr: one submodule per library of the C++ layout. The package
// rcdpr (python/rcdpr/__init__.py) re-exports them as rcdpr.systems, rcdpr.diagrams, ...
#include <pybind11/pybind11.h>

#include "python/src/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_rcdpr, m) {
  m.doc() = "rcdpr: the reconfigurable planar cable-driven parallel robot, its systems framework and learning";
  py::module_ systems = m.def_submodule("systems", "framework, analysis, primitives, the rCDPR blocks");
  py::module_ diagrams = m.def_submodule("diagrams", "DiagramBuilder, Diagram, ClosedLoop, EpisodeMetrics");
  py::module_ optim = m.def_submodule("optim", "the slider priors");
  py::module_ learning = m.def_submodule("learning", "environments, trained actors");
  py::module_ experiments = m.def_submodule("experiments", "the controller registry and runs");
  rcdpr::python::BindFramework(systems);
  rcdpr::python::BindAnalysis(systems);
  rcdpr::python::BindPrimitives(systems);
  rcdpr::python::BindCdpr(systems);
  rcdpr::python::BindDiagrams(diagrams);
  rcdpr::python::BindOptim(optim);
  rcdpr::python::BindLearning(learning);
  rcdpr::python::BindExperiments(experiments);
}
