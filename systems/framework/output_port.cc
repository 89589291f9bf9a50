#include "systems/framework/output_port.h"

#include <stdexcept>

#include "systems/framework/context.h"
#include "systems/framework/port_type.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

OutputPort::OutputPort(const System* system, int index, std::string name, int size,
                       std::shared_ptr<const AbstractValue> abstract_model)
    : system_(system), index_(index), name_(std::move(name)), size_(size), abstract_model_(std::move(abstract_model)) {}

const AbstractValue& OutputPort::abstract_model() const {
  CheckKind(true, "OutputPort::abstract_model");
  return *abstract_model_;
}

std::string OutputPort::DescribeType() const { return internal::DescribePortType(abstract_model_.get(), size_); }

void OutputPort::CheckKind(bool abstract, const char* caller) const {
  if (is_abstract() == abstract) return;
  throw std::logic_error(std::string(caller) + ": " + Describe() + " carries " + DescribeType() + "; use " +
                         (is_abstract() ? "Eval<T> / EvalAbstract" : "Eval"));
}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "OutputPort::Eval");
  if (abstract_model_ != nullptr) CheckKind(false, "OutputPort::Eval");
  return context.EvalOutput(index_);
}

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "OutputPort::Eval");
  CheckKind(true, "OutputPort::Eval");
  return context.EvalAbstractOutput(index_);
}

std::string OutputPort::Describe() const {
  return "output port '" + name_ + "' of system '" + system_->get_name() + "'";
}

}  // namespace rcdpr::systems
