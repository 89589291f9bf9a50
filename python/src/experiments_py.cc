// rcdpr.experiments: the experiment configuration, the controller registry (pi0-pi4,
// computed-torque and lqr), one controller's episode as `rcdpr simulate` runs it, and the agents'
// learning environments.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/slider_swap.h"
#include "experiments/training/agent_environment.h"
#include "python/src/bindings.h"
#include "python/src/controller_episode.h"
#include "python/src/log_columns.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindExperiments(py::module_& m) {
  using experiments::ControllerRegistry;
  using experiments::ExperimentConfig;

  py::class_<ExperimentConfig>(m, "ExperimentConfig", "A whole configuration file: robot, priors, learning.")
      .def_readwrite("cdpr", &ExperimentConfig::cdpr)
      .def_readwrite("prior", &ExperimentConfig::prior)
      .def_readwrite("learning", &ExperimentConfig::learning);
  m.def("LoadExperimentConfig", &experiments::LoadExperimentConfig, py::arg("path"),
        "Reads a configuration file; raises rcdpr.systems.ConfigError naming file, line and field.");
  m.def("ShippedPath", &experiments::ShippedPath, py::arg("relative"),
        "A shipped file, e.g. ShippedPath('config/default.yaml') or ShippedPath('policies').");

  py::class_<experiments::ControllerDefinition>(m, "ControllerDefinition")
      .def_readonly("name", &experiments::ControllerDefinition::name)
      .def_readonly("description", &experiments::ControllerDefinition::description);
  py::class_<ControllerRegistry>(m, "ControllerRegistry")
      .def("Has", &ControllerRegistry::Has, py::arg("name"))
      .def("Get", &ControllerRegistry::Get, py::arg("name"), py::return_value_policy::reference_internal)
      .def("Names", &ControllerRegistry::Names)
      .def("DefaultComparison", &ControllerRegistry::DefaultComparison);
  m.def("BuiltInControllers", &experiments::BuiltInControllers, "pi0-pi4, computed-torque and lqr.");

  py::class_<ControllerEpisode>(m, "ControllerEpisode",
                                "One registered controller on the reference of `seed`, as `rcdpr simulate` runs "
                                "it; `sliders`: 'own', 'fixed' or 'prior'.")
      .def(py::init([](const ControllerRegistry& registry, const std::string& controller,
                       const ExperimentConfig& config, const std::string& policies, std::uint64_t seed,
                       bool measurement_noise, const std::string& sliders) {
             return std::make_unique<ControllerEpisode>(registry, controller, config, policies, seed, measurement_noise,
                                                        experiments::ParseSliderSwap(sliders));
           }),
           py::arg("registry"), py::arg("controller"), py::arg("config"),
           py::arg("policies") = experiments::ShippedPath("policies"), py::arg("seed") = 0,
           py::arg("measurement_noise") = true, py::arg("sliders") = "own")
      .def("duration_s", [](const ControllerEpisode& episode) { return episode.reference().duration_s(); })
      .def(
          "Run", [](ControllerEpisode& episode) { episode.simulation().Run(); },
          "Simulates to the end of the reference.")
      .def("metrics", [](ControllerEpisode& episode) { return episode.simulation().Result().metrics; })
      .def("compute_us_per_step",
           [](ControllerEpisode& episode) { return episode.simulation().Result().compute_us_per_step; })
      .def(
          "log", [](ControllerEpisode& episode) { return LogColumns(episode.simulation().log()); },
          "The closed-loop log as {column: NumPy array} ('time' first).")
      .def(
          "loop", [](ControllerEpisode& episode) -> const cdpr::ClosedLoop& { return episode.simulation().loop(); },
          py::return_value_policy::reference_internal)
      .def(
          "simulator",
          [](ControllerEpisode& episode) -> systems::Simulator& { return episode.simulation().simulator(); },
          py::return_value_policy::reference_internal);

  m.def(
      "MakeAgentEnvironment",
      [](const ExperimentConfig& config, const std::string& agent, const std::string& slider_policy) {
        return experiments::MakeAgentEnvironment(config, cdpr::ParseAgent(agent), slider_policy);
      },
      py::arg("config"), py::arg("agent"), py::arg("slider_policy") = "",
      "The learning environment of agent 'tau', 'end-to-end', 'slider' or 'tension' as `rcdpr train` "
      "trains it (a learning.CdprEnvironment).");
}

}  // namespace rcdpr::python
