#pragma once

#include <Eigen/Core>

#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/controllers/wrench_tension_controller.h"
#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// Computed torque with integral action on the pose error: the model-based controller an engineer
// brings to a robot that differs from its model (a mass, a damping, a tension offset the model does
// not know),
//   w = M (x_d'' + Kp e + Kd e' + Ki z) + D x',   z_{k+1} = z_k + T e_k,   e = x_d - x (measured),
// every control period T, with the tensions by TensionDistribution. z is integrated only while
// the tensions are feasible (conditional integration: no wind-up while the cables saturate; see
// WrenchTensionController). With Kp = 100 /s^2, Kd = 20 /s (the computed-torque gains: a double
// pole at 10 rad/s) the default Ki = 100 /s^3 puts the roots of s^3 + Kd s^2 + Kp s + Ki at -12.8,
// -5.9 and -1.3 rad/s: all real, the integral settling in about 0.75 s. Ports and state:
// WrenchTensionController (its law's memory is z, 3 entries: x, y, phi).
class IntegralComputedTorqueController final : public WrenchTensionController {
 public:
  static constexpr double kDefaultIntegralGainPerS3 = 100.0;

  IntegralComputedTorqueController(
      const CdprModel& model, const ComputedTorqueGains& gains, double control_period_s,
      const Eigen::Vector3d& integral_gain_per_s3 = Eigen::Vector3d::Constant(kDefaultIntegralGainPerS3));

 private:
  Eigen::Vector3d CalcWrench(const TrackingSample& sample, const Eigen::Ref<const Eigen::VectorXd>& integral,
                             Eigen::Ref<Eigen::VectorXd> next_integral) const override;

  ComputedTorqueGains gains_;
  Eigen::Vector3d integral_gain_per_s3_;
  double control_period_s_;
};

}  // namespace rcdpr::cdpr
