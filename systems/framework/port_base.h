#pragma once

#include <memory>
#include <string>

#include "systems/framework/abstract_value.h"

namespace rcdpr::systems {

class System;

// What input and output ports have in common: the system they belong to, their index and name,
// and what they carry, either a vector of a fixed size or an abstract value of one C++ type (a
// trajectory, a message, a struct) whose model gives the type and default.
class PortBase {
 public:
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;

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
  // "input port 'u' of system 'plant'", for error messages.
  std::string Describe() const;

 protected:
  // What a kind of port is called in messages ("input") and which of its calls go with each kind
  // of value ("Eval / FixValue", "Eval<T> / EvalAbstract / FixAbstractValue").
  struct Kind {
    const char* name;
    const char* vector_calls;
    const char* abstract_calls;
  };

  // `abstract_model` null: a vector port of `size`; else an abstract port of the model's type
  // (size 0).
  PortBase(const Kind& kind, const System* system, int index, std::string name, int size,
           std::shared_ptr<const AbstractValue> abstract_model);
  ~PortBase() = default;

  // Throws std::logic_error from `caller` unless the port is abstract exactly when `abstract`;
  // the message names the port, what it carries and the calls that go with it.
  void CheckKind(bool abstract, const char* caller) const;

  const System* system_;
  int index_;

 private:
  Kind kind_;
  std::string name_;
  int size_;
  std::shared_ptr<const AbstractValue> abstract_model_;
};

}  // namespace rcdpr::systems
