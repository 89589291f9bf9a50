#pragma once

#include <Eigen/Core>

#include "systems/cdpr/cdpr_model.h"
#include "systems/controllers/tension_distribution.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// PD gains of the computed-torque law, per axis (x, y, phi).
struct ComputedTorqueGains {
  Eigen::Vector3d position_gain_per_s2 = Eigen::Vector3d::Constant(100.0);
  Eigen::Vector3d velocity_gain_per_s = Eigen::Vector3d::Constant(20.0);
};

// The model-based reference controller (pi0's tension block): computed torque on eq. (2),
//   w = M (x_d'' + Kp (x_d - x) + Kd (x_d' - x')) + D x',
// then tensions by TensionDistribution on P(x, l_s'), sampled every control period and held.
// Ports: inputs "desired_pose", "desired_velocity", "desired_acceleration" (3 each),
// "measured_pose", "measured_velocity" (3 each), "realized_sliders" (4); output "tension_command"
// (4, N, no feedthrough). State: discrete group 0 = [tensions (4), count of control steps whose
// wrench had no feasible tensions].
class ComputedTorqueController final : public LeafSystem {
 public:
  ComputedTorqueController(const CdprModel& model, const ComputedTorqueGains& gains, double control_period_s);

  // Control steps so far whose wrench could not be met within the tension limits.
  long num_infeasible_steps(const Context& context) const;

 private:
  void Update(const Context& context, Eigen::Ref<Eigen::VectorXd> state) const;

  CdprModel model_;
  TensionDistribution distribution_;
  ComputedTorqueGains gains_;
};

}  // namespace rcdpr::systems
