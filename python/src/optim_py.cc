// rcdpr.optim: the slider prior l_s*(x_d) of one desired pose, as `rcdpr prior` solves it.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "optim/prior_config.h"
#include "optim/slider_prior_solver.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindOptim(py::module_& m) {
  using optim::SliderPrior;
  using optim::SliderPriorSolver;

  py::class_<optim::PriorConfig>(m, "PriorConfig")
      .def_readwrite("global_evaluations", &optim::PriorConfig::global_evaluations)
      .def_readwrite("global_starts", &optim::PriorConfig::global_starts)
      .def_readwrite("global_check_every", &optim::PriorConfig::global_check_every)
      .def_readwrite("quality_drop", &optim::PriorConfig::quality_drop)
      .def_readwrite("ipopt_tolerance", &optim::PriorConfig::ipopt_tolerance)
      .def_readwrite("ipopt_max_iterations", &optim::PriorConfig::ipopt_max_iterations);

  py::class_<SliderPrior>(m, "SliderPrior")
      .def_readonly("sliders_m", &SliderPrior::sliders_m)
      .def_readonly("kappa", &SliderPrior::kappa)
      .def_readonly("lambda_", &SliderPrior::lambda)
      .def_readonly("objective", &SliderPrior::objective)
      .def_readonly("converged", &SliderPrior::converged)
      .def_readonly("used_global_search", &SliderPrior::used_global_search)
      .def_readonly("solver", &SliderPrior::solver)
      .def_readonly("iterations", &SliderPrior::iterations)
      .def_readonly("status", &SliderPrior::status);

  py::class_<SliderPriorSolver>(m, "SliderPriorSolver",
                                "The slider priors: cold solves by the global stage and Ipopt, warm solves from "
                                "the previous sliders (optim/slider_prior_solver.h).")
      .def(py::init<const cdpr::CdprModel&, const optim::PriorConfig&>(), py::arg("model"), py::arg("config"))
      .def("SolveCold", &SliderPriorSolver::SolveCold, py::arg("pose"))
      .def("SolveWarm", &SliderPriorSolver::SolveWarm, py::arg("pose"), py::arg("previous_sliders_m"));
}

}  // namespace rcdpr::python
