#pragma once

#include <string>

#include <Eigen/Core>

namespace rcdpr::systems {

class Context;
class System;

// A vector-valued output port of a System. Eval returns the value cached in the Context, computed
// on first use and again only after one of its prerequisites changed.
class OutputPort {
 public:
  OutputPort(const System* system, int index, std::string name, int size);
  OutputPort(const OutputPort&) = delete;
  OutputPort& operator=(const OutputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  int size() const { return size_; }

  const Eigen::VectorXd& Eval(const Context& context) const;

  // "output port 'y' of system 'plant'", for error messages.
  std::string Describe() const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

}  // namespace rcdpr::systems
