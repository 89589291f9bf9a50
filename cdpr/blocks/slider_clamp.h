#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// Implements eq. (1): the velocity-limited slider update. Every dynamics period dt_d the realised
// positions move toward the commanded ones by at most v dt_d:
//   l_s'^k = l_s'^{k-1} + clamp(l_s^{k+1} - l_s'^k, v_min dt_d, v_max dt_d).
// Commands beyond the rail travel are taken at the rail's end stop. Ports: input "commanded" (4, m),
// output "realized" (4, m, no feedthrough). State: discrete group 0, the realised positions (zero
// by default; set with SetPositions).
class SliderClamp final : public systems::LeafSystem {
 public:
  SliderClamp(double period_s, double speed_min_m_per_s, double speed_max_m_per_s, double travel_min_m,
              double travel_max_m);

  void SetPositions(systems::Context* context, const Eigen::Vector4d& positions_m) const;

 private:
  void Step(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> realized) const;

  double min_step_m_;
  double max_step_m_;
  double travel_min_m_;
  double travel_max_m_;
};

}  // namespace rcdpr::cdpr
