#include "systems/framework/input_port.h"

#include <stdexcept>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

InputPort::InputPort(const System* system, int index, std::string name, int size,
                     std::shared_ptr<const AbstractValue> abstract_model)
    : PortBase({"input", "Eval / FixValue", "Eval<T> / EvalAbstract / FixAbstractValue"}, system, index,
               std::move(name), size, std::move(abstract_model)) {}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "InputPort::Eval");
  if (is_abstract()) CheckKind(false, "InputPort::Eval");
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
  if (value.size() != size()) {
    throw std::invalid_argument("InputPort::FixValue: " + Describe() + " has size " + std::to_string(size()) +
                                ", got a value of size " + std::to_string(value.size()));
  }
  context->FixInput(index_, value);
}

void InputPort::FixAbstractValue(Context* context, const AbstractValue& value) const {
  if (context == nullptr) throw std::invalid_argument("InputPort::FixAbstractValue: context is null for " + Describe());
  system_->ValidateContext(*context, "InputPort::FixAbstractValue");
  CheckKind(true, "InputPort::FixAbstractValue");
  if (value.type() != abstract_model().type()) {
    throw std::invalid_argument("InputPort::FixAbstractValue: " + Describe() + " carries " + DescribeType() +
                                ", got a value of type " + value.TypeName());
  }
  context->FixAbstractInput(index_, value);
}

}  // namespace rcdpr::systems
