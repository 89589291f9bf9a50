#pragma once

#include <Eigen/Core>

#include "cdpr/controllers/wrench_tension_controller.h"
#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// PD gains of the computed-torque law, per axis (x, y, phi).
struct ComputedTorqueGains {
  Eigen::Vector3d position_gain_per_s2 = Eigen::Vector3d::Constant(100.0);
  Eigen::Vector3d velocity_gain_per_s = Eigen::Vector3d::Constant(20.0);
};

// The model-based reference controller (pi0's tension block): computed torque on eq. (2),
//   w = M (x_d'' + Kp (x_d - x) + Kd (x_d' - x')) + D x',
// then tensions by TensionDistribution on P(x, l_s'), sampled every control period and held (ports
// and state: WrenchTensionController).
class ComputedTorqueController final : public WrenchTensionController {
 public:
  ComputedTorqueController(const CdprModel& model, const ComputedTorqueGains& gains, double control_period_s);

 private:
  Eigen::Vector3d CalcWrench(const TrackingSample& sample) const override;

  ComputedTorqueGains gains_;
};

}  // namespace rcdpr::cdpr
