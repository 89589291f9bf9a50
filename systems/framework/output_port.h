#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"

namespace rcdpr::systems {

class Context;
class System;

// An output port of a System, carrying a vector of a fixed size or an abstract value of one C++
// type. Eval returns the value cached in the Context, computed on first use and again only after
// one of its prerequisites changed.
class OutputPort {
 public:
  // `abstract_model` null: a vector port of `size`; else an abstract port of the model's type.
  OutputPort(const System* system, int index, std::string name, int size,
             std::shared_ptr<const AbstractValue> abstract_model = nullptr);
  OutputPort(const OutputPort&) = delete;
  OutputPort& operator=(const OutputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  int size() const { return size_; }
  bool is_abstract() const { return abstract_model_ != nullptr; }
  // The model value of an abstract port; throws for a vector port.
  const AbstractValue& abstract_model() const;
  const std::shared_ptr<const AbstractValue>& shared_abstract_model() const { return abstract_model_; }
  // "a vector of size 3" or "an abstract std::string", for messages.
  std::string DescribeType() const;

  // The value of this vector port; throws for an abstract port.
  const Eigen::VectorXd& Eval(const Context& context) const;
  // The value of this abstract port; throws when it is a vector port or its type is not T.
  template <class T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;

  // "output port 'y' of system 'plant'", for error messages.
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
