#include "systems/framework/input_port.h"

#include <stdexcept>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

InputPort::InputPort(const System* system, int index, std::string name, int size)
    : system_(system), index_(index), name_(std::move(name)), size_(size) {}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context, "InputPort::Eval");
  return context.EvalInput(index_);
}

void InputPort::FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  if (context == nullptr) throw std::invalid_argument("InputPort::FixValue: context is null for " + Describe());
  system_->ValidateContext(*context, "InputPort::FixValue");
  if (value.size() != size_) {
    throw std::invalid_argument("InputPort::FixValue: " + Describe() + " has size " + std::to_string(size_) +
                                ", got a value of size " + std::to_string(value.size()));
  }
  context->FixInput(index_, value);
}

std::string InputPort::Describe() const {
  return "input port '" + name_ + "' of system '" + system_->get_name() + "'";
}

}  // namespace rcdpr::systems
