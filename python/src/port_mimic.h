#pragma once

// Stand-ins with the ports of given systems, for checking that a C++ owner would accept them
// before it takes them (python/src/ownership.h): ClosedLoop and DiagramEnv validate the blocks they
// are given and delete them when they throw, which would leave their Python objects dangling. A
// mimic has the original's name, its input and output port names and sizes and the same direct
// feedthrough; building the owner from mimics first raises exactly the errors the real one would,
// with nothing taken yet. Its outputs are zero: it is never simulated.

#include <memory>

#include "diagrams/diagram.h"
#include "systems/framework/system.h"

namespace rcdpr::python {

// A leaf with the ports of `original`; null for a null `original`.
std::unique_ptr<systems::System> MakePortMimic(const systems::System* original);

// A diagram named as `original` with its exported ports, made of one mimic leaf.
std::unique_ptr<diagrams::Diagram> MakeDiagramMimic(const diagrams::Diagram& original);

}  // namespace rcdpr::python
