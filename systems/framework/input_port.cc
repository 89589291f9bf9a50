#include "systems/framework/input_port.h"

#include <stdexcept>

#include "systems/framework/context.h"
#include "systems/framework/port_type.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

InputPort::InputPort(const System* system, int index, std::string name, int size,
                     std::shared_ptr<const AbstractValue> abstract_model)
    : system_(system), index_(index), name_(std::move(name)), size_(size), abstract_model_(std::move(abstract_model)) {}

const AbstractValue& InputPort::abstract_model() const {
  CheckKind(true, "InputPort::abstract_model");
  return *abstract_model_;
}

std::string InputPort::DescribeType() const { return internal::DescribePortType(abstract_model_.get(), size_); }

void InputPort::CheckKind(bool abstract, const char* caller) const {
  if (is_abstract() == abstract) return;
  throw std::logic_error(std::string(caller) + ": " + Describe() + " carries " + DescribeType() + "; use " +
                         (is_abstract() ? "Eval<T> / EvalAbstract / FixAbstractValue" : "Eval / FixValue"));
}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "InputPort::Eval");
  if (abstract_model_ != nullptr) CheckKind(false, "InputPort::Eval");
  return context.EvalInput(index_);
}

const AbstractValue& InputPort::EvalAbstract(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "InputPort::Eval");
  CheckKind(true, "InputPort::Eval");
  return context.EvalAbstractInput(index_);
}

void InputPort::FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  if (context == nullptr) throw std::invalid_argument("InputPort::FixValue: context is null for " + Describe());
  system_->ValidateContext(*context, "InputPort::FixValue");
  CheckKind(false, "InputPort::FixValue");
  if (value.size() != size_) {
    throw std::invalid_argument("InputPort::FixValue: " + Describe() + " has size " + std::to_string(size_) +
                                ", got a value of size " + std::to_string(value.size()));
  }
  context->FixInput(index_, value);
}

void InputPort::FixAbstractValue(Context* context, const AbstractValue& value) const {
  if (context == nullptr) throw std::invalid_argument("InputPort::FixAbstractValue: context is null for " + Describe());
  system_->ValidateContext(*context, "InputPort::FixAbstractValue");
  CheckKind(true, "InputPort::FixAbstractValue");
  if (value.type() != abstract_model_->type()) {
    throw std::invalid_argument("InputPort::FixAbstractValue: " + Describe() + " carries " + DescribeType() +
                                ", got a value of type " + value.TypeName());
  }
  context->FixAbstractInput(index_, value);
}

std::string InputPort::Describe() const {
  return "input port '" + name_ + "' of system '" + system_->get_name() + "'";
}

}  // namespace rcdpr::systems
