#pragma once

// The closed loop's log for Python: {column name: NumPy array}, "time" first, then
// cdpr::ClosedLoop::LogColumnNames() in their order (copies).

#include <pybind11/pybind11.h>

#include "systems/primitives/vector_log.h"

namespace rcdpr::python {

pybind11::dict LogColumns(const systems::VectorLog& log);

}  // namespace rcdpr::python
