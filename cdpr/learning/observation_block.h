#pragma once

#include "cdpr/learning/observation.h"
#include "cdpr/learning/observation_input_block.h"
#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// The normalised eq. (7) state as a block: the observation of every rCDPR learning environment.
// Ports: the six inputs of ObservationInputBlock; output "observation" (22, direct feedthrough).
class ObservationBlock final : public ObservationInputBlock {
 public:
  ObservationBlock(const CdprModel& model, const ObservationScaling& scaling);

 private:
  void CalcOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> observation) const;

  CdprModel model_;
  ObservationScaling scaling_;
};

}  // namespace rcdpr::cdpr
