#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/input_port.h"
#include "systems/framework/output_port.h"

namespace rcdpr::systems {

// Where a subsystem's input port takes its value inside a Diagram.
struct SubsystemInputSource {
  enum class Kind { kUnconnected, kSubsystemOutput, kDiagramInput };
  Kind kind = Kind::kUnconnected;
  int subsystem = -1;  // for kSubsystemOutput
  int port = -1;       // output port of `subsystem`, or the diagram's input port
};

// Where a diagram output port takes its value: an output port of one subsystem.
struct SubsystemOutputRef {
  int subsystem = -1;
  int port = -1;
};

// The common interface of leaf systems and diagrams: named input and output ports (vector or abstract),
// continuous state, discrete state groups, time derivatives, direct-feedthrough information and
// GraphViz drawing. A System holds no run-time data; all of that lives in a Context made by
// CreateDefaultContext. Systems are neither copyable nor movable, so that ports and callbacks can
// refer to them.
class System {
 public:
  System(const System&) = delete;
  System& operator=(const System&) = delete;
  virtual ~System();

  const std::string& get_name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  int num_input_ports() const { return static_cast<int>(input_ports_.size()); }
  int num_output_ports() const { return static_cast<int>(output_ports_.size()); }
  const InputPort& get_input_port(int index) const {
    if (index < 0 || index >= num_input_ports()) ThrowBadPortIndex("get_input_port", "input", index);
    return *input_ports_[index];
  }
  const OutputPort& get_output_port(int index) const {
    if (index < 0 || index >= num_output_ports()) ThrowBadPortIndex("get_output_port", "output", index);
    return *output_ports_[index];
  }
  // The port named `name`; throws, listing the existing names, when there is none.
  const InputPort& GetInputPort(const std::string& name) const;
  const OutputPort& GetOutputPort(const std::string& name) const;

  virtual int num_continuous_states() const = 0;
  virtual int num_discrete_state_groups() const = 0;

  // A new root context with default state and parameters, time 0 and random seed 0.
  std::unique_ptr<Context> CreateDefaultContext() const;
  // Resets `context` (of this system) to time 0, default state (abstract included), parameters
  // and scratch, then re-applies its random seed. Fixed input values are kept.
  void SetDefaultContext(Context* context) const;

  // Writes d/dt of the continuous state of `context` into `derivatives`.
  void CalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const;

  // True when output `output` depends directly (within one evaluation) on input `input`.
  virtual bool HasDirectFeedthrough(int input, int output) const = 0;

  // The system drawn as a GraphViz digraph (diagrams as nested clusters).
  std::string GetGraphvizString() const;

  // Diagram structure; a leaf system has no subsystems.
  virtual int num_subsystems() const { return 0; }
  virtual const System& get_subsystem(int index) const;
  virtual SubsystemInputSource GetSubsystemInputSource(int subsystem, int port) const;
  virtual SubsystemOutputRef GetExportedOutputSource(int output) const;

  // Throws std::logic_error unless `context` is a context of this system.
  void ValidateContext(const Context& context, const char* caller) const {
    if (&context.get_system() != this) ThrowWrongContext(context, caller);
  }

  // GraphViz pieces, used by GetGraphvizString and by diagrams drawing their subsystems: the
  // statements drawing this system with node id `id` (unique in the drawing), and the endpoint
  // ("node:port") of an input or output port of it.
  virtual void AppendGraphviz(const std::string& id, std::string* out) const;
  virtual std::string GraphvizInputEndpoint(const std::string& id, int port) const;
  virtual std::string GraphvizOutputEndpoint(const std::string& id, int port) const;

 protected:
  explicit System(std::string name);

  const InputPort& AddInputPort(std::string name, int size);
  const OutputPort& AddOutputPort(std::string name, int size);
  // Ports carrying an abstract value of the model's type.
  const InputPort& AddAbstractInputPort(std::string name, std::shared_ptr<const AbstractValue> model);
  const OutputPort& AddAbstractOutputPort(std::string name, std::shared_ptr<const AbstractValue> model);

 private:
  // Adds a port to `ports` (input_ports_ or output_ports_) after checking it: a vector port's size
  // >= 0, an abstract port's model, a name not yet taken. `caller` and `kind` ("input", "output")
  // name the call in errors.
  template <class Port>
  const Port& AddPort(std::vector<std::unique_ptr<Port>>* ports, const char* caller, const char* kind, std::string name,
                      int size, bool abstract, std::shared_ptr<const AbstractValue> model);
  [[noreturn]] void ThrowBadPortIndex(const char* caller, const char* kind, int index) const;
  [[noreturn]] void ThrowWrongContext(const Context& context, const char* caller) const;

  std::string name_;
  std::vector<std::unique_ptr<InputPort>> input_ports_;
  std::vector<std::unique_ptr<OutputPort>> output_ports_;
};

}  // namespace rcdpr::systems
