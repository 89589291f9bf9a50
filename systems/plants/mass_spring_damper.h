#pragma once

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// A mass on a linear spring and damper driven by a force: m x'' + c x' + k x = f. Ports: input
// "force" (1, N), output "state" (2: position m, velocity m/s; no feedthrough). State: continuous
// [x, x'], zero by default. The reference plant of the framework's tests and examples, with a
// closed-form solution.
class MassSpringDamper final : public LeafSystem {
 public:
  MassSpringDamper(double mass_kg, double stiffness_n_per_m, double damping_n_s_per_m);

  double mass_kg() const { return mass_kg_; }
  double stiffness_n_per_m() const { return stiffness_n_per_m_; }
  double damping_n_s_per_m() const { return damping_n_s_per_m_; }

  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override;

 private:
  void CalcState(const Context& context, Eigen::Ref<Eigen::VectorXd> state) const;

  double mass_kg_;
  double stiffness_n_per_m_;
  double damping_n_s_per_m_;
};

}  // namespace rcdpr::systems
