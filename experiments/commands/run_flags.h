#pragma once

#include <string>
#include <vector>

#include "experiments/commands/command_line.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/parallel/process_group.h"

namespace rcdpr::experiments {

// The command as typed ("rcdpr compare --out o ..."), for the records a run writes.
std::string CommandText(const CommandLine& line, const std::vector<std::string>& arguments);

// The flags that compare and robustness share.
// The controllers of "--only", each registered; throws UsageError naming the flag, the unknown
// controller and the registered ones.
std::vector<std::string> ControllersOfOnly(const CommandLine& line, const ControllerRegistry& registry);
// The MPI job the process was launched in (LaunchedProcessGroup), or nullptr; throws UsageError
// when "--workers" was given there too (each rank is one worker).
const ProcessGroup* RanksUnlessWorkers(const CommandLine& line);

}  // namespace rcdpr::experiments
