#include "systems/framework/output_port.h"

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

OutputPort::OutputPort(const System* system, int index, std::string name, int size)
    : system_(system), index_(index), name_(std::move(name)), size_(size) {}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "OutputPort::Eval");
  return context.EvalOutput(index_);
}

std::string OutputPort::Describe() const {
  return "output port '" + name_ + "' of system '" + system_->get_name() + "'";
}

}  // namespace rcdpr::systems
