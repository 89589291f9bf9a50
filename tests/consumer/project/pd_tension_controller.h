#pragma once

#include <Eigen/Core>

#include "cdpr/controllers/tension_distribution.h"
#include "cdpr/model/cdpr_model.h"
#include "systems/framework/leaf_system.h"

// A controller of one's own, as a user of the installed rcdpr package writes it: a PD law on the
// pose error, w = Kp (x_d - x) + Kd (x_d' - x'), without the model's feed-forward, whose wrench
// the library's minimum-norm TensionDistribution turns into cable tensions, every control period.
// Gains: x and y at about 16 rad/s (Kp = 25 N/m = m w^2 with the platform's 0.1 kg), damped
// nearly critically together with the platform's own damping (Kd + D = 2 + 1 N s/m: damping ratio
// 0.95), well inside the 50 ms sampling; phi on its own damping. Without feed-forward it lags the
// reference by about D v / Kp (4 mm at 0.1 m/s).
// Ports: inputs "desired_pose", "desired_velocity", "measured_pose", "measured_velocity" (3 each),
// "realized_sliders" (4); output "tension_command" (4, N). State: the held tensions.
class PdTensionController final : public rcdpr::systems::LeafSystem {
 public:
  PdTensionController(const rcdpr::cdpr::CdprModel& model, double control_period_s);

 private:
  void Update(const rcdpr::systems::Context& context, Eigen::Ref<Eigen::VectorXd> tensions) const;

  rcdpr::cdpr::CdprModel model_;
  rcdpr::cdpr::TensionDistribution distribution_;
  Eigen::Vector3d position_gain_;  // N/m, N/m, N m/rad
  Eigen::Vector3d velocity_gain_;  // N s/m, N s/m, N m s/rad
};
