#pragma once

#include <memory>
#include <string>
#include <vector>

#include "systems/framework/system.h"

namespace rcdpr::diagrams {

// A System made of subsystems wired output-to-input, built (and validated) by DiagramBuilder.
// Its input ports are subsystem inputs exported under a name (one diagram input may feed several
// subsystem inputs); its output ports are exported subsystem outputs. Its state is the
// concatenation of its subsystems' state, in subsystem order. Diagrams nest.
class Diagram final : public systems::System {
 public:
  // One subsystem input port fed by a diagram input, or one exported subsystem output.
  struct PortRef {
    int subsystem;
    int port;
  };
  // One connection between two subsystems.
  struct Connection {
    PortRef output;
    PortRef input;
  };

  int num_continuous_states() const override { return num_continuous_states_; }
  int num_discrete_state_groups() const override { return num_discrete_state_groups_; }
  bool HasDirectFeedthrough(int input, int output) const override;

  int num_subsystems() const override { return static_cast<int>(subsystems_.size()); }
  const systems::System& get_subsystem(int index) const override;
  systems::SubsystemInputSource GetSubsystemInputSource(int subsystem, int port) const override;
  systems::SubsystemOutputRef GetExportedOutputSource(int output) const override;

  // The direct subsystem named `name`; throws, listing the names, when there is none.
  const systems::System& GetSubsystemByName(const std::string& name) const;
  // The context of `subsystem` (a direct or nested subsystem of this diagram) inside
  // `diagram_context` (a context of this diagram).
  const systems::Context& GetSubsystemContext(const systems::System& subsystem,
                                              const systems::Context& diagram_context) const;
  systems::Context& GetMutableSubsystemContext(const systems::System& subsystem,
                                               systems::Context* diagram_context) const;

  const std::vector<Connection>& connections() const { return connections_; }

  void AppendGraphviz(const std::string& id, std::string* out) const override;
  std::string GraphvizInputEndpoint(const std::string& id, int port) const override;
  std::string GraphvizOutputEndpoint(const std::string& id, int port) const override;

 private:
  friend class DiagramBuilder;

  Diagram(std::string name, std::vector<std::unique_ptr<systems::System>> subsystems,
          std::vector<Connection> connections, std::vector<std::string> input_names,
          std::vector<std::vector<PortRef>> exported_inputs, std::vector<std::string> output_names,
          std::vector<PortRef> exported_outputs);

  // Path of subsystem indices from this diagram down to `subsystem`, or empty when absent.
  bool FindPath(const systems::System& subsystem, std::vector<int>* path) const;
  void ComputeFeedthrough();

  std::vector<std::unique_ptr<systems::System>> subsystems_;
  std::vector<Connection> connections_;
  std::vector<std::vector<PortRef>> exported_inputs_;  // per diagram input, the subsystem inputs it feeds
  std::vector<PortRef> exported_outputs_;
  // input_sources_[subsystem][port]
  std::vector<std::vector<systems::SubsystemInputSource>> input_sources_;
  std::vector<std::vector<char>> feedthrough_;  // [input][output]
  int num_continuous_states_ = 0;
  int num_discrete_state_groups_ = 0;
};

}  // namespace rcdpr::diagrams
