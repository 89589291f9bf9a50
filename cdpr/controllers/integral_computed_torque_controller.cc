#include "cdpr/controllers/integral_computed_torque_controller.h"

#include <stdexcept>

namespace rcdpr::cdpr {

IntegralComputedTorqueController::IntegralComputedTorqueController(const CdprModel& model,
                                                                   const ComputedTorqueGains& gains,
                                                                   double control_period_s,
                                                                   const Eigen::Vector3d& integral_gain_per_s3)
    : WrenchTensionController("integral_computed_torque", model, control_period_s, 3),
      gains_(gains),
      integral_gain_per_s3_(integral_gain_per_s3),
      control_period_s_(control_period_s) {
  if (!integral_gain_per_s3.allFinite() || (integral_gain_per_s3.array() < 0.0).any()) {
    throw std::invalid_argument("IntegralComputedTorqueController: the integral gains must be finite and >= 0");
  }
}

Eigen::Vector3d IntegralComputedTorqueController::CalcWrench(const TrackingSample& sample,
                                                             const Eigen::Ref<const Eigen::VectorXd>& integral,
                                                             Eigen::Ref<Eigen::VectorXd> next_integral) const {
  const Eigen::Vector3d error = sample.desired_pose - sample.pose;
  const Eigen::Vector3d z = integral.head<3>();
  const Eigen::Vector3d acceleration =
      sample.desired_acceleration + gains_.position_gain_per_s2.cwiseProduct(error) +
      gains_.velocity_gain_per_s.cwiseProduct(sample.desired_velocity - sample.velocity) +
      integral_gain_per_s3_.cwiseProduct(z);
  const Eigen::Vector3d next = z + control_period_s_ * error;
  next_integral.head<3>() = next;
  return model().mass_matrix() * acceleration + model().damping_matrix() * sample.velocity;
}

}  // namespace rcdpr::cdpr
