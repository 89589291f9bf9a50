#include "cdpr/controllers/computed_torque_controller.h"

namespace rcdpr::cdpr {

ComputedTorqueController::ComputedTorqueController(const CdprModel& model, const ComputedTorqueGains& gains,
                                                   double control_period_s)
    : WrenchTensionController("computed_torque", model, control_period_s), gains_(gains) {}

Eigen::Vector3d ComputedTorqueController::CalcWrench(const TrackingSample& sample) const {
  const Eigen::Vector3d acceleration =
      sample.desired_acceleration + gains_.position_gain_per_s2.cwiseProduct(sample.desired_pose - sample.pose) +
      gains_.velocity_gain_per_s.cwiseProduct(sample.desired_velocity - sample.velocity);
  return model().mass_matrix() * acceleration + model().damping_matrix() * sample.velocity;
}

}  // namespace rcdpr::cdpr
