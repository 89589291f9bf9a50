// rcdpr.systems, the framework: Prerequisites, WitnessDirection, InputPort, OutputPort, Context, System and
// LeafSystem (subclassable from Python, see py_leaf_system.h).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>

#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "python/src/lent_objects.h"
#include "python/src/py_leaf_system.h"
#include "systems/config/config_file.h"
#include "systems/framework/context.h"
#include "systems/framework/leaf_system.h"
#include "systems/framework/system.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using systems::Context;
using systems::InputPort;
using systems::LeafSystem;
using systems::OutputPort;
using systems::Prerequisites;
using systems::System;

PyLeafSystem& AsPythonBlock(LeafSystem& system, const char* caller) {
  auto* block = dynamic_cast<PyLeafSystem*>(&system);
  if (block == nullptr) {
    throw std::logic_error(std::string("LeafSystem::") + caller + ": system '" + system.get_name() +
                           "' is a C++ block; Declare* is for blocks written in Python, in their __init__");
  }
  return *block;
}

void BindPrerequisites(py::module_& m) {
  py::class_<Prerequisites>(m, "Prerequisites",
                            "What a computed value depends on; combine with |, e.g. "
                            "Prerequisites.DiscreteState() | Prerequisites.Input(0).")
      .def_static("Nothing", &Prerequisites::Nothing)
      .def_static("Time", &Prerequisites::Time)
      .def_static("ContinuousState", &Prerequisites::ContinuousState)
      .def_static("DiscreteState", &Prerequisites::DiscreteState)
      .def_static("AbstractState", &Prerequisites::AbstractState)
      .def_static("State", &Prerequisites::State)
      .def_static("Parameters", &Prerequisites::Parameters)
      .def_static("Input", &Prerequisites::Input, py::arg("port"))
      .def_static("AllInputs", &Prerequisites::AllInputs)
      .def_static("Everything", &Prerequisites::Everything)
      .def("__or__", &Prerequisites::operator|)
      .def("DependsOnInput", &Prerequisites::DependsOnInput, py::arg("port"));
}

void BindPorts(py::module_& m) {
  py::class_<InputPort>(m, "InputPort")
      .def("get_name", &InputPort::get_name)
      .def("get_index", &InputPort::get_index)
      .def("size", &InputPort::size)
      .def("is_abstract", &InputPort::is_abstract)
      .def("DescribeType", &InputPort::DescribeType)
      .def("get_system", &InputPort::get_system, py::return_value_policy::reference_internal)
      .def(
          "Eval",
          [](const InputPort& port, py::object context) {
            const Eigen::VectorXd& value = port.Eval(ContextOf(context));
            return ValuesIn(context, value.data(), value.size());
          },
          py::arg("context"),
          "The value in `context`: a read-only view into the context (copy it to keep it past the next "
          "change of the context).")
      .def(
          "FixValue",
          [](const InputPort& port, Context& context, const Eigen::VectorXd& value) { port.FixValue(&context, value); },
          py::arg("context"), py::arg("value"))
      .def("Describe", &InputPort::Describe);
  py::class_<OutputPort>(m, "OutputPort")
      .def("get_name", &OutputPort::get_name)
      .def("get_index", &OutputPort::get_index)
      .def("size", &OutputPort::size)
      .def("is_abstract", &OutputPort::is_abstract)
      .def("DescribeType", &OutputPort::DescribeType)
      .def("get_system", &OutputPort::get_system, py::return_value_policy::reference_internal)
      .def(
          "Eval",
          [](const OutputPort& port, py::object context) {
            const Eigen::VectorXd& value = port.Eval(ContextOf(context));
            return ValuesIn(context, value.data(), value.size());
          },
          py::arg("context"), "The value in `context`: a read-only view into the context's cache.")
      .def("Describe", &OutputPort::Describe);
}

// Every method goes through ContextOf, which refuses an expired view (python/src/lent_objects.h).
void BindContext(py::module_& m) {
  auto reads = [](auto method) { return [method](py::handle self) { return (ContextOf(self).*method)(); }; };
  py::class_<Context>(m, "Context",
                      "All run-time data of one System: time, state, parameters, fixed inputs, random seed "
                      "and output cache. Getters return read-only views (copies in a callback, which is lent "
                      "the context for the call only); change values with the Set* methods.")
      .def(
          "get_system", [](py::handle self) -> const System& { return ContextOf(self).get_system(); },
          py::return_value_policy::reference)
      .def("is_root", reads(&Context::is_root))
      .def("get_time", reads(&Context::get_time))
      .def(
          "SetTime", [](py::handle self, double time_s) { MutableContextOf(self).SetTime(time_s); }, py::arg("time_s"))
      .def("num_continuous_states", reads(&Context::num_continuous_states))
      .def("get_continuous_state",
           [](py::handle self) {
             auto state = ContextOf(self).get_continuous_state();
             return ValuesIn(self, state.data(), state.size());
           })
      .def(
          "SetContinuousState",
          [](py::handle self, const Eigen::VectorXd& state) { MutableContextOf(self).SetContinuousState(state); },
          py::arg("state"))
      .def("num_discrete_state_groups", reads(&Context::num_discrete_state_groups))
      .def(
          "get_discrete_state",
          [](py::handle self, int group) {
            auto state = ContextOf(self).get_discrete_state(group);
            return ValuesIn(self, state.data(), state.size());
          },
          py::arg("group") = 0)
      .def(
          "SetDiscreteState",
          [](py::handle self, int group, const Eigen::VectorXd& value) {
            MutableContextOf(self).SetDiscreteState(group, value);
          },
          py::arg("group"), py::arg("value"))
      .def("num_numeric_parameters", reads(&Context::num_numeric_parameters))
      .def(
          "get_numeric_parameter",
          [](py::handle self, int index) {
            const Eigen::VectorXd& value = ContextOf(self).get_numeric_parameter(index);
            return ValuesIn(self, value.data(), value.size());
          },
          py::arg("index"))
      .def(
          "SetNumericParameter",
          [](py::handle self, int index, const Eigen::VectorXd& value) {
            MutableContextOf(self).SetNumericParameter(index, value);
          },
          py::arg("index"), py::arg("value"))
      .def("get_random_seed", reads(&Context::get_random_seed))
      .def(
          "SetRandomSeed", [](py::handle self, std::uint64_t seed) { MutableContextOf(self).SetRandomSeed(seed); },
          py::arg("seed"))
      .def("num_subcontexts", reads(&Context::num_subcontexts))
      .def(
          "get_subcontext",
          [](py::handle self, int index) {
            py::object view = py::cast(&ContextOf(self).get_subcontext(index), py::return_value_policy::reference);
            py::detail::keep_alive_impl(view, self);
            LendWith(self, view);
            return view;
          },
          py::arg("index"))
      .def(
          "get_mutable_subcontext",
          [](py::handle self, int index) {
            py::object view =
                py::cast(&MutableContextOf(self).get_mutable_subcontext(index), py::return_value_policy::reference);
            py::detail::keep_alive_impl(view, self);
            LendWith(self, view);
            return view;
          },
          py::arg("index"))
      .def("DescribeSystem", reads(&Context::DescribeSystem))
      .def(
          "Clone", [](py::handle self) { return ContextOf(self).Clone(); }, py::keep_alive<0, 1>(),
          "A deep, independent copy of this root context (cache invalidated): a branch of the simulation.");
}

void BindSystem(py::module_& m) {
  py::class_<System>(m, "System",
                     "The interface of leaf systems and diagrams: named vector ports, state, GraphViz drawing.")
      .def("get_name", &System::get_name)
      .def("set_name", &System::set_name, py::arg("name"))
      .def("num_input_ports", &System::num_input_ports)
      .def("num_output_ports", &System::num_output_ports)
      .def("get_input_port", &System::get_input_port, py::arg("index"), py::return_value_policy::reference_internal)
      .def("get_output_port", &System::get_output_port, py::arg("index"), py::return_value_policy::reference_internal)
      .def("GetInputPort", &System::GetInputPort, py::arg("name"), py::return_value_policy::reference_internal)
      .def("GetOutputPort", &System::GetOutputPort, py::arg("name"), py::return_value_policy::reference_internal)
      .def("num_continuous_states", &System::num_continuous_states)
      .def("num_discrete_state_groups", &System::num_discrete_state_groups)
      .def("CreateDefaultContext", &System::CreateDefaultContext, py::keep_alive<0, 1>())
      .def(
          "SetDefaultContext", [](const System& system, Context& context) { system.SetDefaultContext(&context); },
          py::arg("context"))
      .def(
          "CalcTimeDerivatives",
          [](const System& system, const Context& context) {
            Eigen::VectorXd derivatives(context.num_continuous_states());
            system.CalcTimeDerivatives(context, derivatives);
            return derivatives;
          },
          py::arg("context"))
      .def("HasDirectFeedthrough", &System::HasDirectFeedthrough, py::arg("input"), py::arg("output"))
      .def("GetGraphvizString", &System::GetGraphvizString)
      .def("num_subsystems", &System::num_subsystems)
      .def("get_subsystem", &System::get_subsystem, py::arg("index"), py::return_value_policy::reference_internal);
}

void BindWitnessDirection(py::module_& m) {
  py::enum_<systems::WitnessDirection>(
      m, "WitnessDirection", "Which sign changes of a witness trigger it (w(t0) < 0 <= w(t1) is positive-going).")
      .value("kPositiveGoing", systems::WitnessDirection::kPositiveGoing)
      .value("kNegativeGoing", systems::WitnessDirection::kNegativeGoing)
      .value("kCrossesZero", systems::WitnessDirection::kCrossesZero);
}

void BindLeafSystem(py::module_& m) {
  py::class_<LeafSystem, PyLeafSystem, System>(
      m, "LeafSystem",
      "A block. Subclass it in Python: call LeafSystem.__init__(self, name), then declare ports, state and "
      "events; output, update and publish callbacks are called as f(context, buffer) with a NumPy array "
      "to fill (publish: f(context)), both lent for the call only (keeping the context is an error). "
      "Override DoCalcTimeDerivatives(context, derivatives) for continuous state.")
      .def(py::init_alias<std::string>(), py::arg("name"))
      .def("num_numeric_parameters", &LeafSystem::num_numeric_parameters)
      .def("num_abstract_parameters", &LeafSystem::num_abstract_parameters)
      .def("num_abstract_states", &LeafSystem::num_abstract_states)
      .def("num_scratch", &LeafSystem::num_scratch)
      .def(
          "DeclareVectorInputPort",
          [](LeafSystem& self, std::string name, int size) -> const InputPort& {
            return AsPythonBlock(self, "DeclareVectorInputPort").DeclareVectorInputPort(std::move(name), size);
          },
          py::arg("name"), py::arg("size"), py::return_value_policy::reference_internal)
      .def(
          "DeclareVectorOutputPort",
          [](LeafSystem& self, std::string name, int size, py::function calc,
             Prerequisites prerequisites) -> const OutputPort& {
            return AsPythonBlock(self, "DeclareVectorOutputPort")
                .DeclarePythonOutputPort(std::move(name), size, std::move(calc), std::move(prerequisites));
          },
          py::arg("name"), py::arg("size"), py::arg("calc"), py::arg("prerequisites") = Prerequisites::Everything(),
          py::return_value_policy::reference_internal)
      .def(
          "DeclareContinuousState",
          [](LeafSystem& self, int size) {
            AsPythonBlock(self, "DeclareContinuousState").DeclareContinuousState(size);
          },
          py::arg("size"))
      .def(
          "DeclareContinuousState",
          [](LeafSystem& self, const Eigen::VectorXd& initial_state) {
            AsPythonBlock(self, "DeclareContinuousState").DeclareContinuousState(initial_state);
          },
          py::arg("initial_state"))
      .def(
          "DeclareDiscreteState",
          [](LeafSystem& self, int size) {
            return AsPythonBlock(self, "DeclareDiscreteState").DeclareDiscreteState(size);
          },
          py::arg("size"))
      .def(
          "DeclareDiscreteState",
          [](LeafSystem& self, const Eigen::VectorXd& initial_state) {
            return AsPythonBlock(self, "DeclareDiscreteState").DeclareDiscreteState(initial_state);
          },
          py::arg("initial_state"))
      .def(
          "DeclareNumericParameter",
          [](LeafSystem& self, const Eigen::VectorXd& value) {
            return AsPythonBlock(self, "DeclareNumericParameter").DeclareNumericParameter(value);
          },
          py::arg("default_value"))
      .def(
          "DeclarePeriodicDiscreteUpdate",
          [](LeafSystem& self, double period_s, double offset_s, int group, py::function update) {
            AsPythonBlock(self, "DeclarePeriodicDiscreteUpdate")
                .DeclarePythonPeriodicDiscreteUpdate(period_s, offset_s, group, std::move(update));
          },
          py::arg("period_s"), py::arg("offset_s"), py::arg("group"), py::arg("update"))
      .def(
          "DeclareWitnessFunction",
          [](LeafSystem& self, std::string name, systems::WitnessDirection direction, py::function calc,
             std::optional<py::function> publish, int group, std::optional<py::function> update) {
            PyLeafSystem& block = AsPythonBlock(self, "DeclareWitnessFunction");
            if (publish.has_value() == update.has_value()) {
              throw std::invalid_argument("LeafSystem.DeclareWitnessFunction: witness '" + name + "' of system '" +
                                          self.get_name() +
                                          "' needs exactly one action: publish=f or group=g, update=f");
            }
            if (publish.has_value()) {
              block.DeclarePythonWitnessPublish(std::move(name), direction, std::move(calc), std::move(*publish));
            } else {
              block.DeclarePythonWitnessUpdate(std::move(name), direction, std::move(calc), group, std::move(*update));
            }
          },
          py::arg("name"), py::arg("direction"), py::arg("calc"), py::kw_only(), py::arg("publish") = py::none(),
          py::arg("group") = -1, py::arg("update") = py::none(),
          "A zero-crossing event: calc(context) -> float; its action is publish(context), or update(context, next) "
          "of discrete group `group`. The simulator ends a step just after the crossing.")
      .def(
          "DeclareInitializationDiscreteUpdate",
          [](LeafSystem& self, int group, py::function update) {
            AsPythonBlock(self, "DeclareInitializationDiscreteUpdate")
                .DeclarePythonInitializationDiscreteUpdate(group, std::move(update));
          },
          py::arg("group"), py::arg("update"))
      .def(
          "DeclarePeriodicPublish",
          [](LeafSystem& self, double period_s, double offset_s, py::function publish) {
            AsPythonBlock(self, "DeclarePeriodicPublish")
                .DeclarePythonPeriodicPublish(period_s, offset_s, std::move(publish));
          },
          py::arg("period_s"), py::arg("offset_s"), py::arg("publish"))
      .def(
          "DeclarePerStepPublish",
          [](LeafSystem& self, py::function publish) {
            AsPythonBlock(self, "DeclarePerStepPublish").DeclarePythonPerStepPublish(std::move(publish));
          },
          py::arg("publish"));
}

}  // namespace

void BindFramework(py::module_& m) {
  py::register_exception<systems::ConfigError>(m, "ConfigError", PyExc_ValueError);
  BindPrerequisites(m);
  BindWitnessDirection(m);
  BindPorts(m);
  BindContext(m);
  BindSystem(m);
  BindLeafSystem(m);
}

}  // namespace rcdpr::python
