// rcdpr.diagrams: DiagramBuilder and Diagram (with the ownership rules of ownership.h).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "diagrams/diagram.h"
#include "diagrams/diagram_builder.h"
#include "python/src/bindings.h"
#include "python/src/ownership.h"
#include "python/src/port_mimic.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using diagrams::Diagram;
using diagrams::DiagramBuilder;
using systems::Context;
using systems::InputPort;
using systems::OutputPort;
using systems::System;

// DiagramBuilder::AddSystem of a Python object. The builder's own check that it is not spent runs
// first (adding nothing raises invalid_argument from an unspent builder, logic_error from a spent
// one), so that AddSystem cannot fail after taking the system over.
void AddToBuilder(py::handle builder_object, py::handle system) {
  DiagramBuilder& builder = builder_object.cast<DiagramBuilder&>();
  try {
    builder.AddSystem(std::unique_ptr<System>());
  } catch (const std::invalid_argument&) {
  }
  builder.AddSystem(TakeSystem(system, builder_object));
}

void BindBuilder(py::module_& m) {
  py::class_<Diagram, System>(m, "Diagram", py::dynamic_attr(),
                              "Subsystems wired output-to-input, made by DiagramBuilder.Build.")
      .def("GetSubsystemByName", &Diagram::GetSubsystemByName, py::arg("name"),
           py::return_value_policy::reference_internal)
      .def("GetSubsystemContext", &Diagram::GetSubsystemContext, py::arg("subsystem"), py::arg("diagram_context"),
           py::return_value_policy::reference, py::keep_alive<0, 3>())
      .def(
          "GetMutableSubsystemContext",
          [](const Diagram& diagram, const System& subsystem, Context& context) -> Context& {
            return diagram.GetMutableSubsystemContext(subsystem, &context);
          },
          py::arg("subsystem"), py::arg("diagram_context"), py::return_value_policy::reference, py::keep_alive<0, 3>());

  py::class_<DiagramBuilder>(m, "DiagramBuilder", py::dynamic_attr(),
                             "Adds systems (taking them over from Python), records connections and exports; "
                             "Build() validates everything at once and raises listing every problem.")
      .def(py::init<>())
      .def(
          "AddSystem",
          [](py::object self, py::object system) {
            AddToBuilder(self, system);
            return system;
          },
          py::arg("system"), "Takes `system` over and returns it, for wiring.")
      .def(
          "AddNamedSystem",
          [](py::object self, const std::string& name, py::object system) {
            system.cast<System&>().set_name(name);
            AddToBuilder(self, system);
            return system;
          },
          py::arg("name"), py::arg("system"))
      .def("Connect", py::overload_cast<const OutputPort&, const InputPort&>(&DiagramBuilder::Connect),
           py::arg("output"), py::arg("input"))
      .def("Connect", py::overload_cast<const System&, const System&>(&DiagramBuilder::Connect), py::arg("source"),
           py::arg("destination"))
      .def("Connect", py::overload_cast<const System&, const InputPort&>(&DiagramBuilder::Connect), py::arg("source"),
           py::arg("input"))
      .def("Connect", py::overload_cast<const OutputPort&, const System&>(&DiagramBuilder::Connect), py::arg("output"),
           py::arg("destination"))
      .def(
          "ConnectInputsByName",
          [](DiagramBuilder& builder, const System& block, const std::map<std::string, const OutputPort*>& signals) {
            builder.ConnectInputsByName(block, signals);
          },
          py::arg("block"), py::arg("signals"))
      .def("ExportInput", &DiagramBuilder::ExportInput, py::arg("input"), py::arg("name"))
      .def("ExportOutput", &DiagramBuilder::ExportOutput, py::arg("output"), py::arg("name"))
      .def(
          "Build",
          [](py::object self, const std::string& name) {
            py::object diagram = py::cast(self.cast<DiagramBuilder&>().Build(name));
            TransferOwned(self, diagram);
            return diagram;
          },
          py::arg("name") = "diagram");
}

}  // namespace

void BindDiagrams(py::module_& m) { BindBuilder(m); }

}  // namespace rcdpr::python
