#pragma once

#include <string>

#include "cdpr/config/cdpr_config.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::experiments {

// Writes a ClosedLoop log as CSV: column "time", then cdpr::ClosedLoop::LogColumnNames(), one
// row per sample (systems::CsvWriter, atomically). simulate's log.csv and compare's
// trajectory_<controller>.csv are such files.
void WriteClosedLoopLog(const std::string& log_csv, const systems::VectorLog& log);

// Reads such a file back, to the last bit (columns in any order, others ignored), as the log of a
// run of the robot of `config`. Throws std::runtime_error naming the file and line (and column) for
// ReadCsv's problems (a missing column, a cell that is not a finite number, a short row, no rows),
// a time that does not increase, and a realised slider position or tension outside the travel or
// limits of the robot by more than 1e-9 m or N (the loop's clamp and tension limits keep them
// inside: the run was made with another configuration).
systems::VectorLog ReadClosedLoopLog(const std::string& log_csv, const cdpr::CdprConfig& config);

}  // namespace rcdpr::experiments
