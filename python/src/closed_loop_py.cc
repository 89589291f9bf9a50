// rcdpr.cdpr, the closed loop: ClosedLoop (its log as NumPy arrays with column names) and
// EpisodeMetrics.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "python/src/bindings.h"
#include "python/src/log_columns.h"
#include "python/src/ownership.h"
#include "python/src/port_mimic.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using cdpr::ClosedLoop;
using systems::Context;
using systems::System;

std::unique_ptr<System> Mimic(py::handle block) {
  return MakePortMimic(block.is_none() ? nullptr : &block.cast<const System&>());
}

void BindClosedLoop(py::module_& m) {
  py::class_<cdpr::ClosedLoopOptions>(m, "ClosedLoopOptions")
      .def(py::init<>())
      .def_readwrite("measurement_noise", &cdpr::ClosedLoopOptions::measurement_noise)
      .def_readwrite("log", &cdpr::ClosedLoopOptions::log)
      .def_readwrite("expected_duration_s", &cdpr::ClosedLoopOptions::expected_duration_s);

  py::class_<ClosedLoop>(m, "ClosedLoop", py::dynamic_attr(),
                         "The closed-loop rCDPR diagram (cdpr/closed_loop/closed_loop.h) with the given blocks in its "
                         "slots: `slider` and `tension`, or one `combined` block; an empty slot becomes a "
                         "diagram input. It takes the blocks over, as DiagramBuilder.AddSystem does.")
      .def(
          "__init__",
          [](py::detail::value_and_holder& v_h, const cdpr::CdprConfig& config, py::object slider, py::object tension,
             py::object combined, const cdpr::ClosedLoopOptions& options) {
            py::handle self(reinterpret_cast<PyObject*>(v_h.inst));
            // Validated on mimics of the blocks first (port_mimic.h), then built with the blocks.
            ClosedLoop(config, {Mimic(slider), Mimic(tension), Mimic(combined)}, options);
            cdpr::ControllerBlocks blocks;
            if (!slider.is_none()) blocks.slider = TakeSystem(slider, self);
            if (!tension.is_none()) blocks.tension = TakeSystem(tension, self);
            if (!combined.is_none()) blocks.combined = TakeSystem(combined, self);
            v_h.value_ptr() = new ClosedLoop(config, std::move(blocks), options);
          },
          py::detail::is_new_style_constructor(), py::arg("config"), py::arg("slider") = py::none(),
          py::arg("tension") = py::none(), py::arg("combined") = py::none(),
          py::arg("options") = cdpr::ClosedLoopOptions())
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
          [](const ClosedLoop& loop, const Context& context) { return cdpr::CalcEpisodeMetrics(loop.GetLog(context)); },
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
  py::class_<cdpr::EpisodeMetrics> metrics(m, "EpisodeMetrics", "What one closed-loop episode achieved.");
  for (const cdpr::EpisodeMetricInfo& info : cdpr::EpisodeMetricList()) {
    auto member = info.member;
    metrics.def_property_readonly(info.name, [member](const cdpr::EpisodeMetrics& value) { return value.*member; });
  }
  metrics.def("named", &cdpr::NamedMetrics, "[(name, value)] in the order of simulate's summary.");
  m.def("CalcEpisodeMetrics", &cdpr::CalcEpisodeMetrics, py::arg("log"));
}

}  // namespace

void BindCdprClosedLoop(py::module_& m) {
  BindClosedLoop(m);
  BindMetrics(m);
}

}  // namespace rcdpr::python
