// rcdpr.cdpr, the robot's learning pieces: the agents of Table I and an agent's environment with
// its tracking statistics.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "cdpr/learning/cdpr_environment.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindCdprLearning(py::module_& m) {
  using learning::DiagramEnv;
  py::enum_<cdpr::Agent>(m, "Agent", "The four agents of Table I.")
      .value("kTau", cdpr::Agent::kTau)
      .value("kEndToEnd", cdpr::Agent::kEndToEnd)
      .value("kSlider", cdpr::Agent::kSlider)
      .value("kTension", cdpr::Agent::kTension);
  m.def("ParseAgent", &cdpr::ParseAgent, py::arg("name"));
  m.def("AgentName", &cdpr::AgentName, py::arg("agent"));

  py::class_<cdpr::EpisodeTracking>(m, "EpisodeTracking")
      .def_readonly("squared_error_sum_m2", &cdpr::EpisodeTracking::squared_error_sum_m2)
      .def_readonly("steps", &cdpr::EpisodeTracking::steps)
      .def_readonly("reference_steps", &cdpr::EpisodeTracking::reference_steps)
      .def_readonly("lifetime_steps", &cdpr::EpisodeTracking::lifetime_steps)
      .def("RmseMm", &cdpr::EpisodeTracking::RmseMm);

  py::class_<cdpr::CdprEnvironment>(m, "CdprEnvironment", "An rCDPR agent's environment and its tracking.")
      .def_property_readonly(
          "env", [](const cdpr::CdprEnvironment& environment) -> DiagramEnv& { return *environment.env; },
          py::return_value_policy::reference_internal)
      .def(
          "tracking", [](const cdpr::CdprEnvironment& environment) { return *environment.tracking; },
          "A copy of the current episode's tracking statistics.");
}

}  // namespace rcdpr::python
