// rcdpr.experiments, robustness studies: a study file, the runs of every controller at every level,
// the verdicts of learning against the model-based controllers of equal cost, and the report.
#include <pybind11/stl.h>

#include "experiments/config/shipped_files.h"
#include "experiments/controllers/policy_sets.h"
#include "experiments/robustness/robustness.h"
#include "experiments/robustness/robustness_report.h"
#include "experiments/robustness/robustness_verdicts.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindRobustness(py::module_& m) {
  using experiments::RobustnessAxis;
  using experiments::RobustnessResult;
  using experiments::RobustnessSpec;
  using experiments::RobustnessVerdict;

  py::class_<RobustnessAxis>(m, "RobustnessAxis",
                             "One axis of a study: a true_robot field and its levels, or a scenario.")
      .def_readonly("name", &RobustnessAxis::name)
      .def_readonly("field", &RobustnessAxis::field)
      .def_readonly("levels", &RobustnessAxis::levels)
      .def("IsScenario", &RobustnessAxis::IsScenario);
  py::class_<experiments::RobustnessStudy>(m, "RobustnessStudy")
      .def_readonly("source", &experiments::RobustnessStudy::source)
      .def_readonly("axes", &experiments::RobustnessStudy::axes);
  m.def("ReadRobustnessStudy", &experiments::ReadRobustnessStudy, py::arg("path"), py::arg("config"),
        "Reads a study file (docs/robustness.md); raises rcdpr.systems.ConfigError naming file, line, field and "
        "level.");

  py::class_<RobustnessSpec>(m, "RobustnessSpec", "What a study runs: controllers, the study, the references.")
      .def(py::init<>())
      .def_readwrite("controllers", &RobustnessSpec::controllers)
      .def_readwrite("study", &RobustnessSpec::study)
      .def_readwrite("references", &RobustnessSpec::references)
      .def_readwrite("first_seed", &RobustnessSpec::first_seed)
      .def_readwrite("workers", &RobustnessSpec::workers);

  py::class_<RobustnessResult>(m, "RobustnessResult", "Every run of a study.")
      .def_readonly("study", &RobustnessResult::study)
      .def_readonly("controllers", &RobustnessResult::controllers)
      .def_readonly("learned", &RobustnessResult::learned)
      .def_readonly("per_set", &RobustnessResult::per_set)
      .def_readonly("set_labels", &RobustnessResult::set_labels)
      .def_readonly("seeds", &RobustnessResult::seeds)
      .def_readonly("divergence_mm", &RobustnessResult::divergence_mm)
      .def_readonly("wall_time_s", &RobustnessResult::wall_time_s)
      .def("SetsOf", &RobustnessResult::SetsOf, py::arg("controller"))
      .def(
          "Run",
          [](const RobustnessResult& result, std::size_t axis, std::size_t level, std::size_t controller,
             std::size_t set, std::size_t reference) {
            const experiments::StudyRun& run = result.At(axis, level, controller, set, reference);
            return py::make_tuple(run.run.metrics, run.run.compute_us_per_step,
                                  experiments::RunOutcomeName(run.outcome));
          },
          py::arg("axis"), py::arg("level"), py::arg("controller"), py::arg("set"), py::arg("reference"),
          "(EpisodeMetrics, CPU us per control step, 'completed' | 'diverged' | 'failed') of one run; raises "
          "IndexError for a run the study does not have.");
  m.def(
      "RunRobustness",
      [](const experiments::ControllerRegistry& registry, const experiments::ExperimentConfig& config,
         const RobustnessSpec& spec, const std::string& policies) {
        return experiments::RunRobustness(registry, config, spec, experiments::FindPolicySets(policies));
      },
      py::arg("registry"), py::arg("config"), py::arg("spec"),
      py::arg("policies") = experiments::ShippedPath("policies"),
      "Runs the study (worker processes) with every set of trained actors in `policies`.");

  py::class_<RobustnessVerdict>(m, "RobustnessVerdict")
      .def_readonly("axis", &RobustnessVerdict::axis)
      .def_readonly("level", &RobustnessVerdict::level)
      .def_readonly("column", &RobustnessVerdict::column)
      .def_readonly("learned", &RobustnessVerdict::learned)
      .def_readonly("model_based", &RobustnessVerdict::model_based)
      .def_property_readonly("mean", [](const RobustnessVerdict& v) { return v.difference.mean; })
      .def_property_readonly("ci_low", [](const RobustnessVerdict& v) { return v.difference.low(); })
      .def_property_readonly("ci_high", [](const RobustnessVerdict& v) { return v.difference.high(); })
      .def_readonly("basis", &RobustnessVerdict::basis)
      .def_readonly("verdict", &RobustnessVerdict::verdict)
      .def_readonly("reason", &RobustnessVerdict::reason);
  m.def("EvaluateRobustness", &experiments::EvaluateRobustness, py::arg("result"));
  m.def("FormatRobustnessReport", &experiments::FormatRobustnessReport, py::arg("result"), py::arg("verdicts"));
  m.def("WriteRobustnessCsv", &experiments::WriteRobustnessCsv, py::arg("result"), py::arg("path"));
}

}  // namespace rcdpr::python
