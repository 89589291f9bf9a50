#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Plays back a precomputed sequence, one value per period: y(t) = values[k] for t_k <= t < t_k+1,
// t_k = k * period (the Simulator's event times), and `initial_value` before the first event.
// For signals computed ahead of a simulation, such as the slider priors along a known reference
// (optim::ComputeSliderPriorSchedule). An event past the last value throws, naming the block.
// Ports: no input, output `output_name` (size n, no direct feedthrough). State: discrete group 0 =
// [held value (n), index of the next value].
class SequenceSource final : public LeafSystem {
 public:
  SequenceSource(const std::string& output_name, std::vector<Eigen::VectorXd> values, double period_s,
                 const Eigen::VectorXd& initial_value);

 private:
  void Advance(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const;

  std::vector<Eigen::VectorXd> values_;
  double period_s_;
  int size_;
};

}  // namespace rcdpr::systems
