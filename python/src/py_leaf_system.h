#pragma once

// A LeafSystem written in Python: the class that Python subclasses of rcdpr.systems.LeafSystem
// instantiate. It makes the Declare* methods callable from the subclass's __init__, turns Python
// callables into the framework's callbacks (outputs, discrete updates, publishes, witnesses) and forwards
// DoCalcTimeDerivatives to a Python override. Callbacks receive the Context and a NumPy array to
// fill, both lent for the call only (python/src/lent_objects.h).
//
// A callback that is a bound method of the block itself is stored as its function, not as the
// bound method: a bound method refers to the block, and the block (in C++) to its callbacks, a
// cycle that Python's garbage collector cannot see. The block's Python object is found again at
// each call; it lives as long as the C++ block (python/src/ownership.h).

#include <pybind11/pybind11.h>

#include <string>

#include "systems/framework/leaf_system.h"

namespace rcdpr::python {

class PyLeafSystem final : public systems::LeafSystem {
 public:
  explicit PyLeafSystem(std::string name) : LeafSystem(std::move(name)) {}

  using LeafSystem::DeclareContinuousState;
  using LeafSystem::DeclareDiscreteState;
  using LeafSystem::DeclareNumericParameter;
  using LeafSystem::DeclareVectorInputPort;

  const systems::OutputPort& DeclarePythonOutputPort(std::string name, int size, pybind11::function calc,
                                                     systems::Prerequisites prerequisites);
  void DeclarePythonPeriodicDiscreteUpdate(double period_s, double offset_s, int group, pybind11::function update);
  void DeclarePythonPeriodicPublish(double period_s, double offset_s, pybind11::function publish);
  void DeclarePythonPerStepPublish(pybind11::function publish);
  // A witness whose action is a publish (f(context)) or, with `update`, a discrete update of
  // `group` (f(context, next)); `calc(context)` returns the witness value.
  void DeclarePythonWitnessPublish(std::string name, systems::WitnessDirection direction, pybind11::function calc,
                                   pybind11::function publish);
  void DeclarePythonWitnessUpdate(std::string name, systems::WitnessDirection direction, pybind11::function calc,
                                  int group, pybind11::function update);
  void DeclarePythonInitializationDiscreteUpdate(int group, pybind11::function update);

  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override;

  // The Python object of this block; throws std::logic_error when there is none any more.
  pybind11::handle PythonSelf() const;

 private:
  // A Python callable as the framework calls it: with the block's Python object first when it
  // was a bound method of the block.
  class Callback {
   public:
    Callback(const PyLeafSystem* block, pybind11::function callable);
    template <class... Args>
    pybind11::object operator()(Args&&... args) const {
      if (method_of_block_) return function_(block_->PythonSelf(), std::forward<Args>(args)...);
      return function_(std::forward<Args>(args)...);
    }

   private:
    const PyLeafSystem* block_;
    pybind11::function function_;
    bool method_of_block_ = false;
  };

  // A Python witness value as the framework takes it: a float (a NumPy scalar or an int will do).
  systems::WitnessFunction::Calc WitnessCalc(Callback calc) const;
};

}  // namespace rcdpr::python
