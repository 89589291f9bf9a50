#pragma once

#include <string>

#include "cdpr/model/cdpr_model.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::experiments {

// The figure of one closed-loop run (Fig. 4-7 of the paper, for one trajectory): the path in the
// frame with rails, cables and platform drawn at a few instants; position error; tensions; slider
// positions and commands; kappa and lambda. Reads `log_csv` (the ClosedLoop log as written by
// WriteClosedLoopLog), writes `png`.
void PlotTrajectory(const std::string& log_csv, const std::string& png, const cdpr::CdprModel& model,
                    const systems::VectorLog& log, const std::string& title);

}  // namespace rcdpr::experiments
