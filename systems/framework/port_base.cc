#include "systems/framework/port_base.h"

#include <stdexcept>

#include "systems/framework/port_type.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

PortBase::PortBase(const Kind& kind, const System* system, int index, std::string name, int size,
                   std::shared_ptr<const AbstractValue> abstract_model)
    : system_(system),
      index_(index),
      kind_(kind),
      name_(std::move(name)),
      size_(size),
      abstract_model_(std::move(abstract_model)) {}

const AbstractValue& PortBase::abstract_model() const {
  CheckKind(true, kind_.name[0] == 'i' ? "InputPort::abstract_model" : "OutputPort::abstract_model");
  return *abstract_model_;
}

std::string PortBase::DescribeType() const { return internal::DescribePortType(abstract_model_.get(), size_); }

std::string PortBase::Describe() const {
  return std::string(kind_.name) + " port '" + name_ + "' of system '" + system_->get_name() + "'";
}

void PortBase::CheckKind(bool abstract, const char* caller) const {
  if (is_abstract() == abstract) return;
  throw std::logic_error(std::string(caller) + ": " + Describe() + " carries " + DescribeType() + "; use " +
                         (is_abstract() ? kind_.abstract_calls : kind_.vector_calls));
}

}  // namespace rcdpr::systems
