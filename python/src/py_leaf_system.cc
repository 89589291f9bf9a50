#include "python/src/py_leaf_system.h"

#include <stdexcept>
#include <utility>

#include "python/src/arrays.h"

namespace py = pybind11;

namespace rcdpr::python {

PyLeafSystem::Callback::Callback(const PyLeafSystem* block, py::function callable) : block_(block) {
  if (py::hasattr(callable, "__self__") && py::hasattr(callable, "__func__") &&
      callable.attr("__self__").ptr() == block->PythonSelf().ptr()) {
    function_ = callable.attr("__func__").cast<py::function>();
    method_of_block_ = true;
  } else {
    function_ = std::move(callable);
  }
}

py::handle PyLeafSystem::PythonSelf() const {
  py::handle self = py::detail::get_object_handle(static_cast<const systems::LeafSystem*>(this),
                                                  py::detail::get_type_info(typeid(systems::LeafSystem)));
  if (!self) throw std::logic_error("LeafSystem '" + get_name() + "': its Python object no longer exists");
  return self;
}

const systems::OutputPort& PyLeafSystem::DeclarePythonOutputPort(std::string name, int size, py::function calc,
                                                                 systems::Prerequisites prerequisites) {
  Callback callback(this, std::move(calc));
  return DeclareVectorOutputPort(
      std::move(name), size,
      [callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> value) {
        callback(py::cast(&context, py::return_value_policy::reference), WritableView(value));
      },
      std::move(prerequisites));
}

void PyLeafSystem::DeclarePythonPeriodicDiscreteUpdate(double period_s, double offset_s, int group,
                                                       py::function update) {
  Callback callback(this, std::move(update));
  DeclarePeriodicDiscreteUpdate(period_s, offset_s, group,
                                [callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
                                  callback(py::cast(&context, py::return_value_policy::reference), WritableView(next));
                                });
}

void PyLeafSystem::DeclarePythonPeriodicPublish(double period_s, double offset_s, py::function publish) {
  Callback callback(this, std::move(publish));
  DeclarePeriodicPublish(period_s, offset_s, [callback](const systems::Context& context) {
    callback(py::cast(&context, py::return_value_policy::reference));
  });
}

void PyLeafSystem::DeclarePythonPerStepPublish(py::function publish) {
  Callback callback(this, std::move(publish));
  DeclarePerStepPublish([callback](const systems::Context& context) {
    callback(py::cast(&context, py::return_value_policy::reference));
  });
}

systems::WitnessFunction::Calc PyLeafSystem::WitnessCalc(Callback calc) {
  return [calc](const systems::Context& context) {
    return calc(py::cast(&context, py::return_value_policy::reference)).cast<double>();
  };
}

void PyLeafSystem::DeclarePythonWitnessPublish(std::string name, systems::WitnessDirection direction, py::function calc,
                                               py::function publish) {
  Callback action(this, std::move(publish));
  DeclareWitnessFunction(
      std::move(name), direction, WitnessCalc(Callback(this, std::move(calc))),
      [action](const systems::Context& context) { action(py::cast(&context, py::return_value_policy::reference)); });
}

void PyLeafSystem::DeclarePythonWitnessUpdate(std::string name, systems::WitnessDirection direction, py::function calc,
                                              int group, py::function update) {
  Callback action(this, std::move(update));
  DeclareWitnessFunction(std::move(name), direction, WitnessCalc(Callback(this, std::move(calc))), group,
                         [action](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
                           action(py::cast(&context, py::return_value_policy::reference), WritableView(next));
                         });
}

void PyLeafSystem::DeclarePythonInitializationDiscreteUpdate(int group, py::function update) {
  Callback callback(this, std::move(update));
  DeclareInitializationDiscreteUpdate(
      group, [callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
        callback(py::cast(&context, py::return_value_policy::reference), WritableView(next));
      });
}

void PyLeafSystem::DoCalcTimeDerivatives(const systems::Context& context,
                                         Eigen::Ref<Eigen::VectorXd> derivatives) const {
  py::function override = py::get_override(static_cast<const systems::LeafSystem*>(this), "DoCalcTimeDerivatives");
  if (!override) {
    LeafSystem::DoCalcTimeDerivatives(context, derivatives);
    return;
  }
  override(py::cast(&context, py::return_value_policy::reference), WritableView(derivatives));
}

}  // namespace rcdpr::python
