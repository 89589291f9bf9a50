#pragma once

#include "learning/observation.h"
#include "learning/observation_input_block.h"
#include "systems/cdpr/cdpr_model.h"

namespace rcdpr::learning {

// The normalised eq. (7) state as a block: the observation of every rCDPR learning environment.
// Ports: the six inputs of ObservationInputBlock; output "observation" (22, direct feedthrough).
class ObservationBlock final : public ObservationInputBlock {
 public:
  ObservationBlock(const systems::CdprModel& model, const ObservationScaling& scaling);

 private:
  void CalcOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> observation) const;

  systems::CdprModel model_;
  ObservationScaling scaling_;
};

}  // namespace rcdpr::learning
