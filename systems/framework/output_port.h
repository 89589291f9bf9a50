#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"
#include "systems/framework/port_base.h"

namespace rcdpr::systems {

class Context;
class System;

// An output port of a System (name, index and what it carries: see PortBase). Eval returns the
// value cached in the Context, computed on first use and again only after one of its
// prerequisites changed.
class OutputPort final : public PortBase {
 public:
  OutputPort(const System* system, int index, std::string name, int size,
             std::shared_ptr<const AbstractValue> abstract_model = nullptr);

  // The value of this vector port; throws for an abstract port.
  const Eigen::VectorXd& Eval(const Context& context) const;
  // The value of this abstract port; throws when it is a vector port or its type is not T.
  template <class T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
};

}  // namespace rcdpr::systems
