#pragma once

#include "cdpr/learning/observation.h"
#include "cdpr/learning/observation_input_block.h"
#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// The normalised observation (eq. (7), or with the feed-forward) as a block: the observation of every rCDPR learning
// environment. Ports: the inputs of ObservationInputBlock for the scaling's variant; output "observation" (22 or 25,
// direct feedthrough).
class ObservationBlock final : public ObservationInputBlock {
 public:
  ObservationBlock(const CdprModel& model, const ObservationScaling& scaling);

 private:
  void CalcOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> observation) const;

  CdprModel model_;
  ObservationScaling scaling_;
};

}  // namespace rcdpr::cdpr
