// rcdpr.systems, the analysis: IntegratorType, IntegratorConfig, SimulatorStatistics, Simulator,
// Linearize and the LQR gains (ContinuousLqr, DiscreteLqr).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "python/src/bindings.h"
#include "python/src/lent_objects.h"
#include "python/src/ownership.h"
#include "systems/analysis/linear_quadratic_regulator.h"
#include "systems/analysis/linearize.h"
#include "systems/analysis/simulator.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindAnalysis(py::module_& m) {
  using systems::Context;
  using systems::IntegratorConfig;
  using systems::Simulator;
  using systems::SimulatorStatistics;
  using systems::System;

  py::enum_<systems::IntegratorType>(m, "IntegratorType")
      .value("kCvodeBdf", systems::IntegratorType::kCvodeBdf)
      .value("kCvodeAdams", systems::IntegratorType::kCvodeAdams)
      .value("kRungeKutta4", systems::IntegratorType::kRungeKutta4);

  py::class_<IntegratorConfig>(m, "IntegratorConfig")
      .def(py::init<>())
      .def_readwrite("type", &IntegratorConfig::type)
      .def_readwrite("relative_tolerance", &IntegratorConfig::relative_tolerance)
      .def_readwrite("absolute_tolerance", &IntegratorConfig::absolute_tolerance)
      .def_readwrite("max_step_s", &IntegratorConfig::max_step_s)
      .def_readwrite("max_steps_per_interval", &IntegratorConfig::max_steps_per_interval)
      .def_readwrite("fixed_step_s", &IntegratorConfig::fixed_step_s)
      .def_readwrite("witness_time_tolerance_s", &IntegratorConfig::witness_time_tolerance_s);

  py::class_<SimulatorStatistics>(m, "SimulatorStatistics")
      .def_readonly("steps", &SimulatorStatistics::steps)
      .def_readonly("integrator_steps", &SimulatorStatistics::integrator_steps)
      .def_readonly("derivative_evaluations", &SimulatorStatistics::derivative_evaluations)
      .def_readonly("discrete_updates", &SimulatorStatistics::discrete_updates)
      .def_readonly("publishes", &SimulatorStatistics::publishes)
      .def_readonly("integrator_resets", &SimulatorStatistics::integrator_resets)
      .def_readonly("witness_events", &SimulatorStatistics::witness_events);

  py::class_<Simulator>(m, "Simulator",
                        "Advances a System in time (see systems/analysis/simulator.h for the event semantics). "
                        "It keeps its system alive; a context given to it becomes the simulator's.")
      .def(py::init([](const System& system, const IntegratorConfig& config) {
             return std::make_unique<Simulator>(system, nullptr, config);
           }),
           py::arg("system"), py::arg("config") = IntegratorConfig(), py::keep_alive<1, 2>())
      .def(py::init([](const System& system, py::object context, const IntegratorConfig& config) {
             return std::make_unique<Simulator>(system, TakeHolder<Context>(context, "this context"), config);
           }),
           py::arg("system"), py::arg("context"), py::arg("config") = IntegratorConfig(), py::keep_alive<1, 2>(),
           py::keep_alive<3, 1>())
      .def("set_integrator_config", &Simulator::set_integrator_config, py::arg("config"))
      .def("set_publish_at_initialization", &Simulator::set_publish_at_initialization, py::arg("publish"),
           "False for a simulator started from a Context.Clone() taken after a run that already published "
           "at the clone's time (the branch's log then does not repeat that sample).")
      .def("get_integrator_config", &Simulator::get_integrator_config)
      .def(
          "set_monitor",
          [](Simulator& simulator, std::optional<py::function> monitor) {
            if (!monitor) {
              simulator.set_monitor(nullptr);
              return;
            }
            simulator.set_monitor([monitor = *monitor](const Context& context) {
              CallWithLentContext(context, "the simulator's monitor", monitor);
            });
          },
          py::arg("monitor"), "monitor(context) after Initialize and every step; None removes it.")
      .def("Initialize", &Simulator::Initialize)
      .def("AdvanceTo", &Simulator::AdvanceTo, py::arg("end_time_s"))
      .def("get_context", &Simulator::get_context, py::return_value_policy::reference_internal)
      .def("get_mutable_context", &Simulator::get_mutable_context, py::return_value_policy::reference_internal)
      .def("get_statistics", &Simulator::get_statistics)
      .def("ResetStatistics", &Simulator::ResetStatistics)
      .def("set_measure_update_time", &Simulator::set_measure_update_time, py::arg("measure"))
      .def(
          "GetUpdateTimings",
          [](const Simulator& simulator) {
            py::list timings;
            for (const Simulator::UpdateTiming& timing : simulator.GetUpdateTimings()) {
              timings.append(py::make_tuple(timing.system->get_name(), timing.calls, timing.cpu_time_s));
            }
            return timings;
          },
          "[(system name, calls, cpu_time_s)] of the discrete updates, when measured.");

  py::class_<systems::LinearizeOptions>(m, "LinearizeOptions")
      .def(py::init<>())
      .def_readwrite("input_port", &systems::LinearizeOptions::input_port)
      .def_readwrite("output_port", &systems::LinearizeOptions::output_port)
      .def_readwrite("relative_step", &systems::LinearizeOptions::relative_step)
      .def_readwrite("minimum_step", &systems::LinearizeOptions::minimum_step);
  py::class_<systems::LinearSystemMatrices>(m, "LinearSystemMatrices")
      .def_readonly("A", &systems::LinearSystemMatrices::A)
      .def_readonly("B", &systems::LinearSystemMatrices::B)
      .def_readonly("C", &systems::LinearSystemMatrices::C)
      .def_readonly("D", &systems::LinearSystemMatrices::D);
  m.def("Linearize", &systems::Linearize, py::arg("system"), py::arg("operating_point"),
        py::arg("options") = systems::LinearizeOptions(),
        "A, B, C, D by central differences about the context's state and the input fixed on options.input_port.");

  py::class_<systems::LqrSolution>(m, "LqrSolution")
      .def_readonly("K", &systems::LqrSolution::K)
      .def_readonly("S", &systems::LqrSolution::S);
  m.def("ContinuousLqr", &systems::ContinuousLqr, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"),
        "u = -K x for x' = A x + B u and the cost integral of x'Qx + u'Ru (S solves the CARE).");
  m.def("DiscreteLqr", &systems::DiscreteLqr, py::arg("A"), py::arg("B"), py::arg("Q"), py::arg("R"),
        "u = -K x for x[k+1] = A x[k] + B u[k] and the cost sum of x'Qx + u'Ru (S solves the DARE).");
}

}  // namespace rcdpr::python
