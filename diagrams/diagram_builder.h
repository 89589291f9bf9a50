#pragma once

#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "diagrams/diagram.h"
#include "systems/framework/system.h"

namespace rcdpr::diagrams {

// Assembles a Diagram: add systems, connect output ports to input ports, export the inputs and
// outputs the diagram shows outside, then Build(). Connect and Export only record; Build()
// validates everything at once and throws one std::logic_error listing every problem: empty or
// duplicate system names, ports of systems not added to this builder, size mismatches, type
// mismatches (a vector port with an abstract one, abstract ports of two C++ types), an input
// fed twice, duplicate exported names, and algebraic loops (cycles through direct-feedthrough
// ports), each naming the systems and ports involved.
class DiagramBuilder {
 public:
  DiagramBuilder() = default;
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;

  // Takes ownership of `system` and returns it for wiring.
  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    static_assert(std::is_base_of_v<systems::System, S>, "AddSystem takes a System");
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<systems::System>(std::move(system)));
    return raw;
  }
  template <class S, class... Args>
  S* AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }
  // Names `system`, then adds it.
  template <class S>
  S* AddNamedSystem(const std::string& name, std::unique_ptr<S> system) {
    CheckNotBuilt("DiagramBuilder::AddNamedSystem");
    if (system != nullptr) system->set_name(name);
    return AddSystem(std::move(system));
  }

  void Connect(const systems::OutputPort& output, const systems::InputPort& input);
  // The same with a system in place of a port: its only output port (as the source) or its only
  // input port (as the destination). Throws std::invalid_argument, naming the system and how many
  // ports it has, when it has not exactly one.
  void Connect(const systems::System& source, const systems::System& destination);
  void Connect(const systems::System& source, const systems::InputPort& input);
  void Connect(const systems::OutputPort& output, const systems::System& destination);
  // Output ports by name, e.g. {"measured_pose", &noise->GetOutputPort("measured_pose")}: the
  // signals of a loop that blocks take by the names of their input ports.
  using Signals = std::map<std::string, const systems::OutputPort*>;
  // Connects every input port of `block` to the signal of the same name (how ClosedLoop wires its
  // controller blocks). Throws std::invalid_argument naming the input port, the block and the
  // signals there are, when a port has no signal of its name.
  void ConnectInputsByName(const systems::System& block, const Signals& signals);
  // Exports `input` as a diagram input named `name`. Exporting several inputs under one name makes
  // one diagram input that feeds all of them. Returns the diagram input index.
  int ExportInput(const systems::InputPort& input, const std::string& name);
  // Exports `output` as a diagram output named `name`; returns the diagram output index.
  int ExportOutput(const systems::OutputPort& output, const std::string& name);

  // Validates the wiring and returns the diagram; the builder is spent afterwards.
  std::unique_ptr<Diagram> Build(const std::string& name = "diagram");

 private:
  struct PendingConnection {
    const systems::OutputPort* output;
    const systems::InputPort* input;
  };
  struct PendingInputExport {
    std::string name;
    std::vector<const systems::InputPort*> inputs;
  };
  struct PendingOutputExport {
    std::string name;
    const systems::OutputPort* output;
  };

  void AddSystemImpl(std::unique_ptr<systems::System> system);
  void CheckNotBuilt(const char* caller) const;
  int IndexOf(const systems::System& system) const;
  void CheckNames(std::vector<std::string>* errors) const;
  void CheckConnections(std::vector<std::string>* errors) const;
  void CheckExports(std::vector<std::string>* errors) const;
  void CheckAlgebraicLoops(std::vector<std::string>* errors) const;

  std::vector<std::unique_ptr<systems::System>> systems_;
  std::vector<PendingConnection> connections_;
  std::vector<PendingInputExport> input_exports_;
  std::vector<PendingOutputExport> output_exports_;
  bool built_ = false;
};

}  // namespace rcdpr::diagrams
