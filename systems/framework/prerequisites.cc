#include "systems/framework/prerequisites.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

Prerequisites Prerequisites::Time() {
  Prerequisites p;
  p.time_ = true;
  return p;
}

Prerequisites Prerequisites::ContinuousState() {
  Prerequisites p;
  p.continuous_state_ = true;
  return p;
}

Prerequisites Prerequisites::DiscreteState() {
  Prerequisites p;
  p.discrete_state_ = true;
  return p;
}

Prerequisites Prerequisites::AbstractState() {
  Prerequisites p;
  p.abstract_state_ = true;
  return p;
}

Prerequisites Prerequisites::Parameters() {
  Prerequisites p;
  p.parameters_ = true;
  return p;
}

Prerequisites Prerequisites::Input(int port) {
  if (port < 0) {
    throw std::invalid_argument("Prerequisites::Input: port index must be >= 0, got " + std::to_string(port));
  }
  Prerequisites p;
  p.inputs_.push_back(port);
  return p;
}

Prerequisites Prerequisites::AllInputs() {
  Prerequisites p;
  p.all_inputs_ = true;
  return p;
}

Prerequisites Prerequisites::Everything() { return Time() | State() | Parameters() | AllInputs(); }

Prerequisites Prerequisites::operator|(const Prerequisites& other) const {
  Prerequisites p = *this;
  p.time_ = time_ || other.time_;
  p.continuous_state_ = continuous_state_ || other.continuous_state_;
  p.discrete_state_ = discrete_state_ || other.discrete_state_;
  p.abstract_state_ = abstract_state_ || other.abstract_state_;
  p.parameters_ = parameters_ || other.parameters_;
  p.all_inputs_ = all_inputs_ || other.all_inputs_;
  p.inputs_.insert(p.inputs_.end(), other.inputs_.begin(), other.inputs_.end());
  return p;
}

bool Prerequisites::DependsOnInput(int port) const {
  return all_inputs_ || std::find(inputs_.begin(), inputs_.end(), port) != inputs_.end();
}

}  // namespace rcdpr::systems
