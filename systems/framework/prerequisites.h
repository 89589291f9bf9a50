#pragma once

#include <vector>

namespace rcdpr::systems {

// What a computed value (an output port, the time derivatives) depends on. The Context uses it to
// invalidate cached outputs only when one of these changes, and DiagramBuilder uses the input part
// to find direct feedthrough (and so algebraic loops). Combine with `|`:
//   Prerequisites::ContinuousState() | Prerequisites::Input(0)
class Prerequisites {
 public:
  static Prerequisites Nothing() { return {}; }
  static Prerequisites Time();
  static Prerequisites ContinuousState();
  static Prerequisites DiscreteState();
  static Prerequisites AbstractState();
  static Prerequisites State() { return ContinuousState() | DiscreteState() | AbstractState(); }
  // Numeric and abstract parameters.
  static Prerequisites Parameters();
  static Prerequisites Input(int port);
  static Prerequisites AllInputs();
  // The conservative default: time, all state, all parameters and all inputs.
  static Prerequisites Everything();

  Prerequisites operator|(const Prerequisites& other) const;

  bool time() const { return time_; }
  bool continuous_state() const { return continuous_state_; }
  bool discrete_state() const { return discrete_state_; }
  bool abstract_state() const { return abstract_state_; }
  bool parameters() const { return parameters_; }
  bool all_inputs() const { return all_inputs_; }
  // True when the value depends on input port `port` (direct feedthrough from it).
  bool DependsOnInput(int port) const;

 private:
  bool time_ = false;
  bool continuous_state_ = false;
  bool discrete_state_ = false;
  bool abstract_state_ = false;
  bool parameters_ = false;
  bool all_inputs_ = false;
  std::vector<int> inputs_;
};

}  // namespace rcdpr::systems
