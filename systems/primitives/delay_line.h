#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// A pure delay of `delay_steps` sampling periods T: every period it shifts its register of the
// last `delay_steps` input samples and outputs the oldest, y(t) = u(t_j) for the sample t_j made
// delay_steps - 1 periods before the last one. An input that changes at a sampling instant t_k
// (the output of a block updated at t_k: the register reads it then as it was, simultaneous
// updates) reaches the output exactly delay_steps * T later; a continuous input is delayed by
// between (delay_steps - 1) T and delay_steps T. Ports: input "u" (size n), output "y" (size n,
// no direct feedthrough). State: discrete group 0, the register [oldest; ...; newest]
// (delay_steps x n values), initially `initial_value` in every slot.
class DelayLine final : public LeafSystem {
 public:
  DelayLine(double period_s, int delay_steps, const Eigen::VectorXd& initial_value);

  int delay_steps() const { return delay_steps_; }
  double delay_s() const { return delay_steps_ * period_s_; }

  // Fills every slot of the register in `context` with `value`: the signal as if it had been
  // `value` for the whole delay (e.g. a platform at rest at the start of an episode).
  void SetRegister(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const;

 private:
  void Shift(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const;

  double period_s_;
  int delay_steps_;
  int size_;
};

}  // namespace rcdpr::systems
