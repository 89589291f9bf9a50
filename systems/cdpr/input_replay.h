#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Replays recorded actuator commands with a zero-order hold: row k of `commands` (tau1..tau4,
// ls1..ls4) holds from times[k] to times[k + 1], the last row after its time. The combined
// controller block of `rcdpr simulate --controller open-loop`. Ports: outputs "tension_command"
// (4, N) and "slider_command" (4, m), depending on time only.
class InputReplay final : public LeafSystem {
 public:
  // Throws std::invalid_argument unless times increase strictly and commands has 8 columns.
  InputReplay(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& commands);

 private:
  int RowAt(double time_s) const;

  Eigen::VectorXd times_s_;
  Eigen::MatrixXd commands_;
};

}  // namespace rcdpr::systems
