#include "python/src/log_columns.h"

#include <pybind11/eigen.h>

#include "cdpr/closed_loop/closed_loop.h"

namespace py = pybind11;

namespace rcdpr::python {

py::dict LogColumns(const systems::VectorLog& log) {
  py::dict columns;
  columns["time"] = Eigen::VectorXd(log.sample_times());
  const auto data = log.data();
  for (const std::string& name : cdpr::ClosedLoop::LogColumnNames()) {
    columns[py::str(name)] = Eigen::VectorXd(data.row(cdpr::ClosedLoop::LogRow(name)).transpose());
  }
  return columns;
}

}  // namespace rcdpr::python
