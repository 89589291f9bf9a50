#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"
#include "systems/framework/port_base.h"

namespace rcdpr::systems {

class Context;
class System;

// An input port of a System (name, index and what it carries: see PortBase). The value lives in a
// Context: it comes from the output port it is connected to inside a Diagram, or from a value
// fixed with FixValue / FixAbstractValue on the context where the port is left unconnected.
class InputPort final : public PortBase {
 public:
  InputPort(const System* system, int index, std::string name, int size,
            std::shared_ptr<const AbstractValue> abstract_model = nullptr);

  // The value of this vector port in `context` (a context of this port's system). Throws when
  // the port is neither connected nor fixed, or is abstract.
  const Eigen::VectorXd& Eval(const Context& context) const;
  // The value of this abstract port; throws when it is a vector port or its type is not T.
  template <class T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
  // Fixes the value of this (unconnected) vector port in `context`.
  void FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const;
  // Fixes the value of this (unconnected) abstract port; `value` must have the port's type.
  void FixAbstractValue(Context* context, const AbstractValue& value) const;
};

}  // namespace rcdpr::systems
