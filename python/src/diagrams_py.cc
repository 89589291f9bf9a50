// rcdpr.diagrams: DiagramBuilder and Diagram (with the ownership rules of ownership.h), the
// closed-loop rCDPR (ClosedLoop, its log as NumPy arrays with column names) and EpisodeMetrics.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "diagrams/closed_loop.h"
#include "diagrams/diagram.h"
#include "diagrams/diagram_builder.h"
#include "diagrams/episode_metrics.h"
#include "python/src/bindings.h"
#include "python/src/log_columns.h"
#include "python/src/ownership.h"
#include "python/src/port_mimic.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using diagrams::ClosedLoop;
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

std::unique_ptr<System> Mimic(py::handle block) {
  return MakePortMimic(block.is_none() ? nullptr : &block.cast<const System&>());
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
      .def("Connect", py::overload_cast<const System&, const InputPort&>(&DiagramBuilder::Connect),
           py::arg("source"), py::arg("input"))
      .def("Connect", py::overload_cast<const OutputPort&, const System&>(&DiagramBuilder::Connect),
           py::arg("output"), py::arg("destination"))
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

void BindClosedLoop(py::module_& m) {
  py::class_<diagrams::ClosedLoopOptions>(m, "ClosedLoopOptions")
      .def(py::init<>())
      .def_readwrite("measurement_noise", &diagrams::ClosedLoopOptions::measurement_noise)
      .def_readwrite("log", &diagrams::ClosedLoopOptions::log)
      .def_readwrite("expected_duration_s", &diagrams::ClosedLoopOptions::expected_duration_s);

  py::class_<ClosedLoop>(m, "ClosedLoop", py::dynamic_attr(),
                         "The closed-loop rCDPR diagram (diagrams/closed_loop.h) with the given blocks in its "
                         "slots: `slider` and `tension`, or one `combined` block; an empty slot becomes a "
                         "diagram input. It takes the blocks over, as DiagramBuilder.AddSystem does.")
      .def(
          "__init__",
          [](py::detail::value_and_holder& v_h, const systems::CdprConfig& config, py::object slider,
             py::object tension, py::object combined, const diagrams::ClosedLoopOptions& options) {
            py::handle self(reinterpret_cast<PyObject*>(v_h.inst));
            // Validated on mimics of the blocks first (port_mimic.h), then built with the blocks.
            ClosedLoop(config, {Mimic(slider), Mimic(tension), Mimic(combined)}, options);
            diagrams::ControllerBlocks blocks;
            if (!slider.is_none()) blocks.slider = TakeSystem(slider, self);
            if (!tension.is_none()) blocks.tension = TakeSystem(tension, self);
            if (!combined.is_none()) blocks.combined = TakeSystem(combined, self);
            v_h.value_ptr() = new ClosedLoop(config, std::move(blocks), options);
          },
          py::detail::is_new_style_constructor(), py::arg("config"), py::arg("slider") = py::none(),
          py::arg("tension") = py::none(), py::arg("combined") = py::none(),
          py::arg("options") = diagrams::ClosedLoopOptions())
      .def("diagram", &ClosedLoop::diagram, py::return_value_policy::reference_internal)
      .def(
          "PrepareEpisode",
          [](const ClosedLoop& loop, Context& context, std::uint64_t seed, const Eigen::Vector4d& sliders) {
            loop.PrepareEpisode(&context, seed, sliders);
          },
          py::arg("context"), py::arg("seed"), py::arg("initial_sliders_m") = Eigen::Vector4d::Zero().eval())
      .def("GetDuration", &ClosedLoop::GetDuration, py::arg("context"))
      .def(
          "GetLog", [](const ClosedLoop& loop, const Context& context) { return LogColumns(loop.GetLog(context)); },
          py::arg("context"), "The log as {column: NumPy array}: 'time', then LogColumnNames() (copies).")
      .def(
          "GetMetrics",
          [](const ClosedLoop& loop, const Context& context) {
            return diagrams::CalcEpisodeMetrics(loop.GetLog(context));
          },
          py::arg("context"))
      .def_static("LogColumnNames", &ClosedLoop::LogColumnNames)
      .def_static("LogRow", &ClosedLoop::LogRow, py::arg("column"))
      .def("config", &ClosedLoop::config, py::return_value_policy::reference_internal)
      .def("model", &ClosedLoop::model, py::return_value_policy::reference_internal)
      .def("plant", &ClosedLoop::plant, py::return_value_policy::reference_internal)
      .def("trajectory", &ClosedLoop::trajectory, py::return_value_policy::reference_internal)
      .def("slider_clamp", &ClosedLoop::slider_clamp, py::return_value_policy::reference_internal)
      .def("tension_limits", &ClosedLoop::tension_limits, py::return_value_policy::reference_internal)
      .def("slider_block", &ClosedLoop::slider_block, py::return_value_policy::reference_internal)
      .def("tension_block", &ClosedLoop::tension_block, py::return_value_policy::reference_internal);
}

void BindMetrics(py::module_& m) {
  py::class_<diagrams::EpisodeMetrics> metrics(m, "EpisodeMetrics", "What one closed-loop episode achieved.");
  for (const diagrams::EpisodeMetricInfo& info : diagrams::EpisodeMetricList()) {
    auto member = info.member;
    metrics.def_property_readonly(info.name, [member](const diagrams::EpisodeMetrics& value) { return value.*member; });
  }
  metrics.def("named", &diagrams::NamedMetrics, "[(name, value)] in the order of simulate's summary.");
  m.def("CalcEpisodeMetrics", &diagrams::CalcEpisodeMetrics, py::arg("log"));
}

}  // namespace

void BindDiagrams(py::module_& m) {
  BindBuilder(m);
  BindClosedLoop(m);
  BindMetrics(m);
}

}  // namespace rcdpr::python
