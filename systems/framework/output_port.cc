#include "systems/framework/output_port.h"

#include <stdexcept>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

OutputPort::OutputPort(const System* system, int index, std::string name, int size,
                       std::shared_ptr<const AbstractValue> abstract_model)
    : PortBase({"output", "Eval", "Eval<T> / EvalAbstract"}, system, index, std::move(name), size,
               std::move(abstract_model)) {}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "OutputPort::Eval");
  if (is_abstract()) CheckKind(false, "OutputPort::Eval");
  return context.EvalOutput(index_);
}

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "OutputPort::Eval");
  CheckKind(true, "OutputPort::Eval");
  return context.EvalAbstractOutput(index_);
}

}  // namespace rcdpr::systems
