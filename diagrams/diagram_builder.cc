#include "diagrams/diagram_builder.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace rcdpr::diagrams {
namespace {

// Whether two ports carry the same abstract type (both abstract, one C++ type).
bool SameAbstractType(const systems::AbstractValue* a, const systems::AbstractValue* b) {
  return a != nullptr && b != nullptr && a->type() == b->type();
}

}  // namespace

using systems::InputPort;
using systems::OutputPort;
using systems::System;

void DiagramBuilder::CheckNotBuilt(const char* caller) const {
  if (built_) throw std::logic_error(std::string(caller) + ": this builder already built its diagram");
}

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system) {
  CheckNotBuilt("DiagramBuilder::AddSystem");
  if (system == nullptr) throw std::invalid_argument("DiagramBuilder::AddSystem: system is null");
  systems_.push_back(std::move(system));
}

void DiagramBuilder::Connect(const OutputPort& output, const InputPort& input) {
  CheckNotBuilt("DiagramBuilder::Connect");
  connections_.push_back({&output, &input});
}

namespace {

const OutputPort& OnlyOutputPort(const System& source, const std::string& other_end) {
  if (source.num_output_ports() != 1) {
    throw std::invalid_argument("DiagramBuilder::Connect: connecting system '" + source.get_name() + "' to " +
                                other_end + " needs one output port on it (it has " +
                                std::to_string(source.num_output_ports()) + "); connect a port instead");
  }
  return source.get_output_port(0);
}

const InputPort& OnlyInputPort(const System& destination, const std::string& other_end) {
  if (destination.num_input_ports() != 1) {
    throw std::invalid_argument("DiagramBuilder::Connect: connecting " + other_end + " to system '" +
                                destination.get_name() + "' needs one input port on it (it has " +
                                std::to_string(destination.num_input_ports()) + "); connect a port instead");
  }
  return destination.get_input_port(0);
}

}  // namespace

void DiagramBuilder::Connect(const System& source, const System& destination) {
  CheckNotBuilt("DiagramBuilder::Connect");
  const OutputPort& output = OnlyOutputPort(source, "system '" + destination.get_name() + "'");
  Connect(output, OnlyInputPort(destination, "system '" + source.get_name() + "'"));
}

void DiagramBuilder::Connect(const System& source, const InputPort& input) {
  CheckNotBuilt("DiagramBuilder::Connect");
  Connect(OnlyOutputPort(source, input.Describe()), input);
}

void DiagramBuilder::Connect(const OutputPort& output, const System& destination) {
  CheckNotBuilt("DiagramBuilder::Connect");
  Connect(output, OnlyInputPort(destination, output.Describe()));
}

void DiagramBuilder::ConnectInputsByName(const System& block, const Signals& signals) {
  CheckNotBuilt("DiagramBuilder::ConnectInputsByName");
  for (int i = 0; i < block.num_input_ports(); ++i) {
    const InputPort& input = block.get_input_port(i);
    const auto found = signals.find(input.get_name());
    if (found == signals.end()) {
      std::string offered;
      for (const auto& [name, port] : signals) offered += (offered.empty() ? "" : ", ") + name;
      throw std::invalid_argument("DiagramBuilder::ConnectInputsByName: " + input.Describe() +
                                  " has no signal of its name; the signals are: " + offered);
    }
    Connect(*found->second, input);
  }
}

int DiagramBuilder::ExportInput(const InputPort& input, const std::string& name) {
  CheckNotBuilt("DiagramBuilder::ExportInput");
  for (std::size_t k = 0; k < input_exports_.size(); ++k) {
    if (input_exports_[k].name == name) {
      input_exports_[k].inputs.push_back(&input);
      return static_cast<int>(k);
    }
  }
  input_exports_.push_back({name, {&input}});
  return static_cast<int>(input_exports_.size()) - 1;
}

int DiagramBuilder::ExportOutput(const OutputPort& output, const std::string& name) {
  CheckNotBuilt("DiagramBuilder::ExportOutput");
  output_exports_.push_back({name, &output});
  return static_cast<int>(output_exports_.size()) - 1;
}

int DiagramBuilder::IndexOf(const System& system) const {
  for (std::size_t i = 0; i < systems_.size(); ++i) {
    if (systems_[i].get() == &system) return static_cast<int>(i);
  }
  return -1;
}

void DiagramBuilder::CheckNames(std::vector<std::string>* errors) const {
  std::map<std::string, std::vector<int>> by_name;
  for (std::size_t i = 0; i < systems_.size(); ++i) {
    const std::string& name = systems_[i]->get_name();
    if (name.empty()) {
      errors->push_back("system #" + std::to_string(i) + " (in order of AddSystem) has an empty name");
    } else {
      by_name[name].push_back(static_cast<int>(i));
    }
  }
  for (const auto& [name, indices] : by_name) {
    if (indices.size() < 2) continue;
    std::string list;
    for (int i : indices) list += (list.empty() ? "#" : ", #") + std::to_string(i);
    errors->push_back("duplicate system name '" + name + "' (systems " + list +
                      "); give each system a unique name with set_name or AddNamedSystem");
  }
}

void DiagramBuilder::CheckConnections(std::vector<std::string>* errors) const {
  for (const PendingConnection& c : connections_) {
    bool registered = true;
    for (const System* system : {&c.output->get_system(), &c.input->get_system()}) {
      if (IndexOf(*system) < 0) {
        errors->push_back("Connect: system '" + system->get_name() + "' (connecting " + c.output->Describe() + " to " +
                          c.input->Describe() + ") was not added to this builder");
        registered = false;
      }
    }
    if (registered && (c.output->is_abstract() || c.input->is_abstract())) {
      if (!SameAbstractType(c.output->shared_abstract_model().get(), c.input->shared_abstract_model().get())) {
        errors->push_back("Connect: mismatched types connecting " + c.output->Describe() + " (" +
                          c.output->DescribeType() + ") to " + c.input->Describe() + " (" + c.input->DescribeType() +
                          ")");
      }
    } else if (registered && c.output->size() != c.input->size()) {
      errors->push_back("Connect: mismatched sizes connecting output port '" + c.output->get_name() + "' (size " +
                        std::to_string(c.output->size()) + ") of system '" + c.output->get_system().get_name() +
                        "' to input port '" + c.input->get_name() + "' (size " + std::to_string(c.input->size()) +
                        ") of system '" + c.input->get_system().get_name() + "'");
    }
  }
  // Each input may have one source: a connection or a diagram input.
  std::map<const InputPort*, std::vector<std::string>> sources;
  std::vector<const InputPort*> order;
  auto add_source = [&](const InputPort* input, std::string source) {
    if (sources.find(input) == sources.end()) order.push_back(input);
    sources[input].push_back(std::move(source));
  };
  for (const PendingConnection& c : connections_) add_source(c.input, c.output->Describe());
  for (const PendingInputExport& e : input_exports_) {
    for (const InputPort* input : e.inputs) add_source(input, "diagram input '" + e.name + "'");
  }
  for (const InputPort* input : order) {
    const auto& list = sources[input];
    if (list.size() < 2) continue;
    std::string joined;
    for (const auto& s : list) joined += (joined.empty() ? "" : " and by ") + s;
    errors->push_back(input->Describe() + " is connected more than once: by " + joined);
  }
}

void DiagramBuilder::CheckExports(std::vector<std::string>* errors) const {
  for (const PendingInputExport& e : input_exports_) {
    if (e.name.empty())
      errors->push_back("ExportInput: an exported input of " + e.inputs.front()->Describe() + " has an empty name");
    for (const InputPort* input : e.inputs) {
      if (IndexOf(input->get_system()) < 0) {
        errors->push_back("ExportInput: system '" + input->get_system().get_name() + "' (exporting " +
                          input->Describe() + " as '" + e.name + "') was not added to this builder");
      }
      const InputPort& first = *e.inputs.front();
      if (input->is_abstract() || first.is_abstract()) {
        if (!SameAbstractType(input->shared_abstract_model().get(), first.shared_abstract_model().get())) {
          errors->push_back("ExportInput: diagram input '" + e.name + "' feeds " + first.Describe() + " (" +
                            first.DescribeType() + ") and " + input->Describe() + " (" + input->DescribeType() + ")");
        }
      } else if (input->size() != first.size()) {
        errors->push_back("ExportInput: diagram input '" + e.name + "' feeds " + e.inputs.front()->Describe() +
                          " (size " + std::to_string(e.inputs.front()->size()) + ") and " + input->Describe() +
                          " (size " + std::to_string(input->size()) + ")");
      }
    }
  }
  std::set<std::string> output_names;
  for (const PendingOutputExport& e : output_exports_) {
    if (e.name.empty()) errors->push_back("ExportOutput: the export of " + e.output->Describe() + " has an empty name");
    if (!output_names.insert(e.name).second) {
      errors->push_back("ExportOutput: two diagram outputs are named '" + e.name + "'");
    }
    if (IndexOf(e.output->get_system()) < 0) {
      errors->push_back("ExportOutput: system '" + e.output->get_system().get_name() + "' (exporting " +
                        e.output->Describe() + " as '" + e.name + "') was not added to this builder");
    }
  }
}

void DiagramBuilder::CheckAlgebraicLoops(std::vector<std::string>* errors) const {
  // Nodes: every output port of every subsystem. An edge (s,o) -> (t,p) exists when (s,o) feeds an
  // input i of t and t has direct feedthrough from i to p; a cycle is an algebraic loop.
  struct Edge {
    int to;
    const InputPort* via;
  };
  std::vector<int> base(systems_.size() + 1, 0);
  for (std::size_t s = 0; s < systems_.size(); ++s) base[s + 1] = base[s] + systems_[s]->num_output_ports();
  const int num_nodes = base.back();
  std::vector<const OutputPort*> node_port(num_nodes);
  for (std::size_t s = 0; s < systems_.size(); ++s) {
    for (int o = 0; o < systems_[s]->num_output_ports(); ++o) node_port[base[s] + o] = &systems_[s]->get_output_port(o);
  }
  std::vector<std::vector<Edge>> edges(num_nodes);
  for (const PendingConnection& c : connections_) {
    const int from_system = IndexOf(c.output->get_system());
    const int to_system = IndexOf(c.input->get_system());
    if (from_system < 0 || to_system < 0) continue;
    const System& target = *systems_[to_system];
    for (int o = 0; o < target.num_output_ports(); ++o) {
      if (target.HasDirectFeedthrough(c.input->get_index(), o)) {
        edges[base[from_system] + c.output->get_index()].push_back({base[to_system] + o, c.input});
      }
    }
  }

  // Tarjan's strongly connected components; each component with a cycle is reported once.
  std::vector<int> index(num_nodes, -1), low(num_nodes, 0), component(num_nodes, -1);
  std::vector<char> on_stack(num_nodes, 0);
  std::vector<int> stack;
  int next_index = 0, num_components = 0;
  std::function<void(int)> connect = [&](int v) {
    index[v] = low[v] = next_index++;
    stack.push_back(v);
    on_stack[v] = 1;
    for (const Edge& e : edges[v]) {
      if (index[e.to] < 0) {
        connect(e.to);
        low[v] = std::min(low[v], low[e.to]);
      } else if (on_stack[e.to]) {
        low[v] = std::min(low[v], index[e.to]);
      }
    }
    if (low[v] == index[v]) {
      int w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = 0;
        component[w] = num_components;
      } while (w != v);
      ++num_components;
    }
  };
  for (int v = 0; v < num_nodes; ++v) {
    if (index[v] < 0) connect(v);
  }

  std::vector<char> reported(num_components, 0);
  for (int start = 0; start < num_nodes; ++start) {
    const int c = component[start];
    if (reported[c]) continue;
    // Breadth-first search inside the component for the shortest way back to `start`.
    std::vector<int> parent(num_nodes, -2);
    std::vector<const InputPort*> parent_via(num_nodes, nullptr);
    std::vector<int> queue{start};
    bool closed = false;
    const InputPort* closing_via = nullptr;
    int closing_node = -1;
    for (std::size_t head = 0; head < queue.size() && !closed; ++head) {
      const int v = queue[head];
      for (const Edge& e : edges[v]) {
        if (component[e.to] != c) continue;
        if (e.to == start) {
          closed = true;
          closing_node = v;
          closing_via = e.via;
          break;
        }
        if (parent[e.to] == -2) {
          parent[e.to] = v;
          parent_via[e.to] = e.via;
          queue.push_back(e.to);
        }
      }
    }
    if (!closed) continue;
    reported[c] = 1;
    std::vector<int> path{closing_node};
    while (path.back() != start) path.push_back(parent[path.back()]);
    std::reverse(path.begin(), path.end());
    std::string text;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const OutputPort& port = *node_port[path[k]];
      text += "output '" + port.get_name() + "' of '" + port.get_system().get_name() + "' -> ";
      const InputPort* via = k + 1 < path.size() ? parent_via[path[k + 1]] : closing_via;
      text += "input '" + via->get_name() + "' of '" + via->get_system().get_name() + "' -> ";
    }
    const OutputPort& first = *node_port[start];
    text += "output '" + first.get_name() + "' of '" + first.get_system().get_name() + "'";
    errors->push_back("algebraic loop (a cycle through direct-feedthrough ports): " + text);
  }
}

std::unique_ptr<Diagram> DiagramBuilder::Build(const std::string& name) {
  CheckNotBuilt("DiagramBuilder::Build");
  std::vector<std::string> errors;
  if (name.empty()) errors.push_back("the diagram's name is empty");
  CheckNames(&errors);
  CheckConnections(&errors);
  CheckExports(&errors);
  CheckAlgebraicLoops(&errors);
  if (!errors.empty()) {
    std::string message = "DiagramBuilder::Build: diagram '" + name + "' has " + std::to_string(errors.size()) +
                          (errors.size() == 1 ? " problem:" : " problems:");
    for (const auto& e : errors) message += "\n  - " + e;
    throw std::logic_error(message);
  }

  std::vector<Diagram::Connection> connections;
  for (const PendingConnection& c : connections_) {
    connections.push_back({{IndexOf(c.output->get_system()), c.output->get_index()},
                           {IndexOf(c.input->get_system()), c.input->get_index()}});
  }
  std::vector<std::string> input_names, output_names;
  std::vector<std::vector<Diagram::PortRef>> exported_inputs;
  for (const PendingInputExport& e : input_exports_) {
    input_names.push_back(e.name);
    exported_inputs.emplace_back();
    for (const InputPort* input : e.inputs) {
      exported_inputs.back().push_back({IndexOf(input->get_system()), input->get_index()});
    }
  }
  std::vector<Diagram::PortRef> exported_outputs;
  for (const PendingOutputExport& e : output_exports_) {
    output_names.push_back(e.name);
    exported_outputs.push_back({IndexOf(e.output->get_system()), e.output->get_index()});
  }
  built_ = true;
  return std::unique_ptr<Diagram>(new Diagram(name, std::move(systems_), std::move(connections), std::move(input_names),
                                              std::move(exported_inputs), std::move(output_names),
                                              std::move(exported_outputs)));
}

}  // namespace rcdpr::diagrams
