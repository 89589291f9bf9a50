#include "cdpr/learning/observation_block.h"

namespace rcdpr::cdpr {

ObservationBlock::ObservationBlock(const CdprModel& model, const ObservationScaling& scaling)
    : ObservationInputBlock("observation", scaling.variant), model_(model), scaling_(scaling) {
  DeclareVectorOutputPort("observation", ObservationSizeOf(scaling.variant), &ObservationBlock::CalcOutput,
                          systems::Prerequisites::AllInputs());
}

void ObservationBlock::CalcOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> observation) const {
  CalcObservation(model_, scaling_, ReadObservationInputs(context), observation);
}

}  // namespace rcdpr::cdpr
