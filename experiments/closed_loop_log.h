#pragma once

#include <string>

#include "systems/primitives/vector_log.h"

namespace rcdpr::experiments {

// Writes a ClosedLoop log as CSV: column "time", then diagrams::ClosedLoop::LogColumnNames(), one
// row per sample (systems::CsvWriter, atomically). simulate's log.csv and compare's
// trajectory_<controller>.csv are such files.
void WriteClosedLoopLog(const std::string& log_csv, const systems::VectorLog& log);

}  // namespace rcdpr::experiments
