#pragma once

#include <string>

#include <Eigen/Core>

namespace rcdpr::systems {

class Context;
class System;

// A vector-valued input port of a System: its name, size and index. The value lives in a Context:
// it comes from the output port it is connected to inside a Diagram, or from a value fixed with
// FixValue on the context where the port is left unconnected.
class InputPort {
 public:
  InputPort(const System* system, int index, std::string name, int size);
  InputPort(const InputPort&) = delete;
  InputPort& operator=(const InputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  int size() const { return size_; }

  // The value of this port in `context` (a context of this port's system). Throws when the port is
  // neither connected nor fixed.
  const Eigen::VectorXd& Eval(const Context& context) const;
  // Fixes the value of this (unconnected) port in `context`.
  void FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const;

  // "input port 'u' of system 'plant'", for error messages.
  std::string Describe() const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

}  // namespace rcdpr::systems
