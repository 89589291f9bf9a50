#include "systems/framework/system.h"

#include <stdexcept>

#include "systems/framework/context_tree_builder.h"
#include "systems/framework/graphviz_text.h"
#include "systems/framework/instruction_set.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Links the instruction-set check (run before main) into every program that has a System.
[[maybe_unused]] const char* const kBuildInstructionSet = BuildInstructionSet();

System::System(std::string name) : name_(std::move(name)) {}

System::~System() = default;

void System::ThrowBadPortIndex(const char* caller, const char* kind, int index) const {
  const int count = std::string(kind) == "input" ? num_input_ports() : num_output_ports();
  throw std::out_of_range("System::" + std::string(caller) + ": system '" + name_ + "' has " + std::to_string(count) +
                          " " + kind + " ports, asked for index " + std::to_string(index));
}

const InputPort& System::GetInputPort(const std::string& name) const {
  std::string names;
  for (const auto& port : input_ports_) {
    if (port->get_name() == name) return *port;
    names += (names.empty() ? "'" : ", '") + port->get_name() + "'";
  }
  throw std::invalid_argument("System::GetInputPort: system '" + name_ + "' has no input port '" + name +
                              "' (it has: " + (names.empty() ? "none" : names) + ")");
}

const OutputPort& System::GetOutputPort(const std::string& name) const {
  std::string names;
  for (const auto& port : output_ports_) {
    if (port->get_name() == name) return *port;
    names += (names.empty() ? "'" : ", '") + port->get_name() + "'";
  }
  throw std::invalid_argument("System::GetOutputPort: system '" + name_ + "' has no output port '" + name +
                              "' (it has: " + (names.empty() ? "none" : names) + ")");
}

std::unique_ptr<Context> System::CreateDefaultContext() const { return internal::ContextTreeBuilder::Build(*this); }

void System::SetDefaultContext(Context* context) const {
  if (context == nullptr) throw std::invalid_argument("System::SetDefaultContext: context is null");
  ValidateContext(*context, "System::SetDefaultContext");
  context->SetTime(0.0);
  internal::ContextTreeBuilder::ResetToDefaults(context);
  context->SetRandomSeed(context->get_random_seed());
}

void System::CalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const {
  ValidateContext(context, "System::CalcTimeDerivatives");
  if (derivatives.size() != context.num_continuous_states()) {
    throw std::invalid_argument(
        "System::CalcTimeDerivatives: system '" + name_ + "' has " + std::to_string(context.num_continuous_states()) +
        " continuous states, got a derivative vector of size " + std::to_string(derivatives.size()));
  }
  for (const Context* leaf : context.leaves_with_continuous_state_) {
    leaf->leaf_->DoCalcTimeDerivatives(
        *leaf, derivatives.segment(leaf->continuous_offset_ - context.continuous_offset_, leaf->continuous_size_));
  }
}

const System& System::get_subsystem(int index) const {
  throw std::out_of_range("System::get_subsystem: system '" + name_ + "' has no subsystems, asked for index " +
                          std::to_string(index));
}

SubsystemInputSource System::GetSubsystemInputSource(int subsystem, int /*port*/) const {
  get_subsystem(subsystem);
  return {};
}

SubsystemOutputRef System::GetExportedOutputSource(int output) const {
  throw std::logic_error("System::GetExportedOutputSource: system '" + name_ + "' is not a diagram, asked for output " +
                         std::to_string(output));
}

void System::ThrowWrongContext(const Context& context, const char* caller) const {
  throw std::logic_error(std::string(caller) + ": system '" + name_ + "' was given a context of system '" +
                         context.get_system().get_name() + "'");
}

std::string System::GetGraphvizString() const {
  std::string out = "digraph " + internal::QuoteForGraphviz(name_) + " {\n  rankdir=LR;\n  node [shape=record];\n";
  AppendGraphviz("s", &out);
  return out + "}\n";
}

void System::AppendGraphviz(const std::string& id, std::string* out) const {
  std::string inputs;
  for (int i = 0; i < num_input_ports(); ++i) {
    inputs += (i ? "|<u" : "<u") + std::to_string(i) + "> " + internal::EscapeRecordField(input_ports_[i]->get_name());
  }
  std::string outputs;
  for (int i = 0; i < num_output_ports(); ++i) {
    outputs +=
        (i ? "|<y" : "<y") + std::to_string(i) + "> " + internal::EscapeRecordField(output_ports_[i]->get_name());
  }
  *out += "  " + id + " [label=\"{{" + inputs + "}|" + internal::EscapeRecordField(name_) + "|{" + outputs + "}}\"];\n";
}

std::string System::GraphvizInputEndpoint(const std::string& id, int port) const {
  return id + ":u" + std::to_string(port);
}

std::string System::GraphvizOutputEndpoint(const std::string& id, int port) const {
  return id + ":y" + std::to_string(port);
}

template <class Port>
const Port& System::AddPort(std::vector<std::unique_ptr<Port>>* ports, const char* caller, const char* kind,
                            std::string name, int size, bool abstract, std::shared_ptr<const AbstractValue> model) {
  const std::string port = std::string(kind) + " port '" + name + "' of system '" + name_ + "'";
  if (size < 0)
    throw std::invalid_argument(std::string(caller) + ": " + port + " must have size >= 0, got " +
                                std::to_string(size));
  if (abstract && model == nullptr)
    throw std::invalid_argument(std::string(caller) + ": " + port + " needs a model value");
  for (const auto& existing : *ports) {
    if (existing->get_name() == name) {
      throw std::invalid_argument("System::Add" + std::string(kind[0] == 'i' ? "Input" : "Output") + "Port: system '" +
                                  name_ + "' already has an " + kind + " port '" + name + "'");
    }
  }
  ports->push_back(
      std::make_unique<Port>(this, static_cast<int>(ports->size()), std::move(name), size, std::move(model)));
  return *ports->back();
}

const InputPort& System::AddInputPort(std::string name, int size) {
  return AddPort(&input_ports_, "System::AddInputPort", "input", std::move(name), size, false, nullptr);
}

const InputPort& System::AddAbstractInputPort(std::string name, std::shared_ptr<const AbstractValue> model) {
  return AddPort(&input_ports_, "System::AddAbstractInputPort", "input", std::move(name), 0, true, std::move(model));
}

const OutputPort& System::AddOutputPort(std::string name, int size) {
  return AddPort(&output_ports_, "System::AddOutputPort", "output", std::move(name), size, false, nullptr);
}

const OutputPort& System::AddAbstractOutputPort(std::string name, std::shared_ptr<const AbstractValue> model) {
  return AddPort(&output_ports_, "System::AddAbstractOutputPort", "output", std::move(name), 0, true, std::move(model));
}

}  // namespace rcdpr::systems
