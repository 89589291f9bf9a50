#include "diagrams/diagram.h"

#include <stdexcept>

#include "systems/framework/graphviz_text.h"

namespace rcdpr::diagrams {

using systems::Context;
using systems::SubsystemInputSource;
using systems::SubsystemOutputRef;
using systems::System;

Diagram::Diagram(std::string name, std::vector<std::unique_ptr<System>> subsystems, std::vector<Connection> connections,
                 std::vector<std::string> input_names, std::vector<std::vector<PortRef>> exported_inputs,
                 std::vector<std::string> output_names, std::vector<PortRef> exported_outputs)
    : System(std::move(name)),
      subsystems_(std::move(subsystems)),
      connections_(std::move(connections)),
      exported_inputs_(std::move(exported_inputs)),
      exported_outputs_(std::move(exported_outputs)) {
  input_sources_.resize(subsystems_.size());
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    input_sources_[s].resize(subsystems_[s]->num_input_ports());
    num_continuous_states_ += subsystems_[s]->num_continuous_states();
    num_discrete_state_groups_ += subsystems_[s]->num_discrete_state_groups();
  }
  for (const Connection& c : connections_) {
    input_sources_[c.input.subsystem][c.input.port] = {SubsystemInputSource::Kind::kSubsystemOutput, c.output.subsystem,
                                                       c.output.port};
  }
  for (std::size_t k = 0; k < exported_inputs_.size(); ++k) {
    const PortRef& first = exported_inputs_[k].front();
    const systems::InputPort& inner = subsystems_[first.subsystem]->get_input_port(first.port);
    if (inner.is_abstract()) {
      AddAbstractInputPort(input_names[k], inner.shared_abstract_model());
    } else {
      AddInputPort(input_names[k], inner.size());
    }
    for (const PortRef& ref : exported_inputs_[k]) {
      input_sources_[ref.subsystem][ref.port] = {SubsystemInputSource::Kind::kDiagramInput, -1, static_cast<int>(k)};
    }
  }
  for (std::size_t k = 0; k < exported_outputs_.size(); ++k) {
    const PortRef& ref = exported_outputs_[k];
    const systems::OutputPort& inner = subsystems_[ref.subsystem]->get_output_port(ref.port);
    if (inner.is_abstract()) {
      AddAbstractOutputPort(output_names[k], inner.shared_abstract_model());
    } else {
      AddOutputPort(output_names[k], inner.size());
    }
  }
  ComputeFeedthrough();
}

void Diagram::ComputeFeedthrough() {
  // Which subsystem outputs each subsystem output reaches in one evaluation, walked from each
  // diagram input.
  feedthrough_.assign(num_input_ports(), std::vector<char>(num_output_ports(), 0));
  std::vector<std::vector<std::vector<PortRef>>> consumers(subsystems_.size());
  for (std::size_t s = 0; s < subsystems_.size(); ++s) consumers[s].resize(subsystems_[s]->num_output_ports());
  for (const Connection& c : connections_) consumers[c.output.subsystem][c.output.port].push_back(c.input);

  for (int k = 0; k < num_input_ports(); ++k) {
    std::vector<std::vector<char>> reached(subsystems_.size());
    for (std::size_t s = 0; s < subsystems_.size(); ++s) reached[s].assign(subsystems_[s]->num_output_ports(), 0);
    std::vector<PortRef> inputs = exported_inputs_[k];
    while (!inputs.empty()) {
      const PortRef input = inputs.back();
      inputs.pop_back();
      const System& system = *subsystems_[input.subsystem];
      for (int o = 0; o < system.num_output_ports(); ++o) {
        if (reached[input.subsystem][o] || !system.HasDirectFeedthrough(input.port, o)) continue;
        reached[input.subsystem][o] = 1;
        const auto& next = consumers[input.subsystem][o];
        inputs.insert(inputs.end(), next.begin(), next.end());
      }
    }
    for (int o = 0; o < num_output_ports(); ++o) {
      feedthrough_[k][o] = reached[exported_outputs_[o].subsystem][exported_outputs_[o].port];
    }
  }
}

bool Diagram::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  get_output_port(output);
  return feedthrough_[input][output] != 0;
}

const System& Diagram::get_subsystem(int index) const {
  if (index < 0 || index >= num_subsystems()) {
    throw std::out_of_range("Diagram::get_subsystem: diagram '" + get_name() + "' has " +
                            std::to_string(num_subsystems()) + " subsystems, asked for index " + std::to_string(index));
  }
  return *subsystems_[index];
}

SubsystemInputSource Diagram::GetSubsystemInputSource(int subsystem, int port) const {
  get_subsystem(subsystem).get_input_port(port);
  return input_sources_[subsystem][port];
}

SubsystemOutputRef Diagram::GetExportedOutputSource(int output) const {
  get_output_port(output);
  return {exported_outputs_[output].subsystem, exported_outputs_[output].port};
}

const System& Diagram::GetSubsystemByName(const std::string& name) const {
  std::string names;
  for (const auto& subsystem : subsystems_) {
    if (subsystem->get_name() == name) return *subsystem;
    names += (names.empty() ? "'" : ", '") + subsystem->get_name() + "'";
  }
  throw std::invalid_argument("Diagram::GetSubsystemByName: diagram '" + get_name() + "' has no subsystem '" + name +
                              "' (it has: " + (names.empty() ? "none" : names) + ")");
}

bool Diagram::FindPath(const System& subsystem, std::vector<int>* path) const {
  for (int i = 0; i < num_subsystems(); ++i) {
    const System& child = *subsystems_[i];
    path->push_back(i);
    if (&child == &subsystem) return true;
    const auto* child_diagram = dynamic_cast<const Diagram*>(&child);
    if (child_diagram != nullptr && child_diagram->FindPath(subsystem, path)) return true;
    path->pop_back();
  }
  return false;
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& diagram_context) const {
  ValidateContext(diagram_context, "Diagram::GetSubsystemContext");
  std::vector<int> path;
  if (!FindPath(subsystem, &path)) {
    throw std::invalid_argument("Diagram::GetSubsystemContext: system '" + subsystem.get_name() +
                                "' is not a subsystem of diagram '" + get_name() + "'");
  }
  const Context* context = &diagram_context;
  for (int index : path) context = &context->get_subcontext(index);
  return *context;
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* diagram_context) const {
  if (diagram_context == nullptr) {
    throw std::invalid_argument("Diagram::GetMutableSubsystemContext: diagram context is null");
  }
  return const_cast<Context&>(GetSubsystemContext(subsystem, *diagram_context));
}

void Diagram::AppendGraphviz(const std::string& id, std::string* out) const {
  *out += "  subgraph cluster_" + id + " {\n  label=" + systems::internal::QuoteForGraphviz(get_name()) + ";\n";
  for (int k = 0; k < num_input_ports(); ++k) {
    *out += "  " + id + "_u" + std::to_string(k) +
            " [shape=rarrow, label=" + systems::internal::QuoteForGraphviz(get_input_port(k).get_name()) + "];\n";
  }
  for (int k = 0; k < num_output_ports(); ++k) {
    *out += "  " + id + "_y" + std::to_string(k) +
            " [shape=rarrow, label=" + systems::internal::QuoteForGraphviz(get_output_port(k).get_name()) + "];\n";
  }
  for (int s = 0; s < num_subsystems(); ++s) subsystems_[s]->AppendGraphviz(id + "_" + std::to_string(s), out);
  *out += "  }\n";
  auto child_id = [&id](int s) { return id + "_" + std::to_string(s); };
  for (const Connection& c : connections_) {
    *out += "  " +
            subsystems_[c.output.subsystem]->GraphvizOutputEndpoint(child_id(c.output.subsystem), c.output.port) +
            " -> " + subsystems_[c.input.subsystem]->GraphvizInputEndpoint(child_id(c.input.subsystem), c.input.port) +
            ";\n";
  }
  for (int k = 0; k < num_input_ports(); ++k) {
    for (const PortRef& ref : exported_inputs_[k]) {
      *out += "  " + GraphvizInputEndpoint(id, k) + " -> " +
              subsystems_[ref.subsystem]->GraphvizInputEndpoint(child_id(ref.subsystem), ref.port) + ";\n";
    }
  }
  for (int k = 0; k < num_output_ports(); ++k) {
    const PortRef& ref = exported_outputs_[k];
    *out += "  " + subsystems_[ref.subsystem]->GraphvizOutputEndpoint(child_id(ref.subsystem), ref.port) + " -> " +
            GraphvizOutputEndpoint(id, k) + ";\n";
  }
}

std::string Diagram::GraphvizInputEndpoint(const std::string& id, int port) const {
  return id + "_u" + std::to_string(port);
}

std::string Diagram::GraphvizOutputEndpoint(const std::string& id, int port) const {
  return id + "_y" + std::to_string(port);
}

}  // namespace rcdpr::diagrams
