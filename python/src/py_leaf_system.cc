#include "python/src/py_leaf_system.h"

#include <stdexcept>
#include <utility>

#include "python/src/lent_objects.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

// Calls f(context, buffer) with `block`'s context and the buffer to fill, both lent for the call
// (python/src/lent_objects.h); `callback` names it in errors.
template <class F>
void CallFilling(const systems::System* block, const char* callback, const F& f, const systems::Context& context,
                 Eigen::Ref<Eigen::VectorXd> buffer) {
  FillThroughCopy(buffer, [&](py::handle array) {
    CallWithLentContext(
        context, callback, [&](py::handle view) { return f(view, array); }, block);
  });
}

}  // namespace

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
      [this, callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> value) {
        CallFilling(this, "an output's calc", callback, context, value);
      },
      std::move(prerequisites));
}

void PyLeafSystem::DeclarePythonPeriodicDiscreteUpdate(double period_s, double offset_s, int group,
                                                       py::function update) {
  Callback callback(this, std::move(update));
  DeclarePeriodicDiscreteUpdate(period_s, offset_s, group,
                                [this, callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
                                  CallFilling(this, "a periodic discrete update", callback, context, next);
                                });
}

void PyLeafSystem::DeclarePythonPeriodicPublish(double period_s, double offset_s, py::function publish) {
  Callback callback(this, std::move(publish));
  DeclarePeriodicPublish(period_s, offset_s, [this, callback](const systems::Context& context) {
    CallWithLentContext(context, "a periodic publish", callback, this);
  });
}

void PyLeafSystem::DeclarePythonPerStepPublish(py::function publish) {
  Callback callback(this, std::move(publish));
  DeclarePerStepPublish([this, callback](const systems::Context& context) {
    CallWithLentContext(context, "a per-step publish", callback, this);
  });
}

systems::WitnessFunction::Calc PyLeafSystem::WitnessCalc(Callback calc) const {
  return [this, calc](const systems::Context& context) {
    return CallWithLentContext(context, "a witness function", calc, this).cast<double>();
  };
}

void PyLeafSystem::DeclarePythonWitnessPublish(std::string name, systems::WitnessDirection direction, py::function calc,
                                               py::function publish) {
  Callback action(this, std::move(publish));
  DeclareWitnessFunction(std::move(name), direction, WitnessCalc(Callback(this, std::move(calc))),
                         [this, action](const systems::Context& context) {
                           CallWithLentContext(context, "a witness publish", action, this);
                         });
}

void PyLeafSystem::DeclarePythonWitnessUpdate(std::string name, systems::WitnessDirection direction, py::function calc,
                                              int group, py::function update) {
  Callback action(this, std::move(update));
  DeclareWitnessFunction(std::move(name), direction, WitnessCalc(Callback(this, std::move(calc))), group,
                         [this, action](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
                           CallFilling(this, "a witness update", action, context, next);
                         });
}

void PyLeafSystem::DeclarePythonInitializationDiscreteUpdate(int group, py::function update) {
  Callback callback(this, std::move(update));
  DeclareInitializationDiscreteUpdate(
      group, [this, callback](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
        CallFilling(this, "an initialization update", callback, context, next);
      });
}

void PyLeafSystem::DoCalcTimeDerivatives(const systems::Context& context,
                                         Eigen::Ref<Eigen::VectorXd> derivatives) const {
  py::function override = py::get_override(static_cast<const systems::LeafSystem*>(this), "DoCalcTimeDerivatives");
  if (!override) {
    LeafSystem::DoCalcTimeDerivatives(context, derivatives);
    return;
  }
  CallFilling(this, "DoCalcTimeDerivatives", override, context, derivatives);
}

}  // namespace rcdpr::python
