#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"

namespace rcdpr::systems {

class Context;
class System;

// An input port of a System: its name, index and what it carries, either a vector of a fixed size
// or an abstract value of one C++ type (a trajectory, a message, a struct). The value lives in a
// Context: it comes from the output port it is connected to inside a Diagram, or from a value
// fixed with FixValue / FixAbstractValue on the context where the port is left unconnected.
class InputPort {
 public:
  // `abstract_model` null: a vector port of `size`; else an abstract port of the model's type
  // (size 0).
  InputPort(const System* system, int index, std::string name, int size,
            std::shared_ptr<const AbstractValue> abstract_model = nullptr);
  InputPort(const InputPort&) = delete;
  InputPort& operator=(const InputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  int size() const { return size_; }
  bool is_abstract() const { return abstract_model_ != nullptr; }
  // The model value of an abstract port (its type and default); throws for a vector port.
  const AbstractValue& abstract_model() const;
  const std::shared_ptr<const AbstractValue>& shared_abstract_model() const { return abstract_model_; }
  // "a vector of size 3" or "an abstract std::string", for messages.
  std::string DescribeType() const;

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

  // "input port 'u' of system 'plant'", for error messages.
  std::string Describe() const;

 private:
  void CheckKind(bool abstract, const char* caller) const;

  const System* system_;
  int index_;
  std::string name_;
  int size_;
  std::shared_ptr<const AbstractValue> abstract_model_;
};

}  // namespace rcdpr::systems
