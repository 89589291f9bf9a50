// rcdpr.cdpr, the robot: configuration (CdprConfig from YAML), the model (pulling map, kappa,
// lambda) and the blocks (plant, slider clamp, noise, reference, replay, controllers).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "cdpr/blocks/cdpr_plant.h"
#include "cdpr/blocks/input_replay.h"
#include "cdpr/blocks/measurement_noise.h"
#include "cdpr/blocks/slider_clamp.h"
#include "cdpr/config/cdpr_config.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/controllers/tension_distribution.h"
#include "cdpr/model/cdpr_model.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using namespace cdpr;
using systems::Context;
using systems::LeafSystem;

void BindConfig(py::module_& m) {
  py::class_<CableMount>(m, "CableMount")
      .def_readwrite("rail_origin_m", &CableMount::rail_origin_m)
      .def_readwrite("rail_angle_rad", &CableMount::rail_angle_rad)
      .def_readwrite("attachment_m", &CableMount::attachment_m);
  py::class_<CdprParameters>(m, "CdprParameters", "The robot of a configuration's section 'robot'.")
      .def(py::init<>())
      .def_readwrite("frame_side_m", &CdprParameters::frame_side_m)
      .def_readwrite("cables", &CdprParameters::cables)
      .def_readwrite("slider_min_m", &CdprParameters::slider_min_m)
      .def_readwrite("slider_max_m", &CdprParameters::slider_max_m)
      .def_readwrite("platform_width_m", &CdprParameters::platform_width_m)
      .def_readwrite("platform_height_m", &CdprParameters::platform_height_m)
      .def_readwrite("mass_kg", &CdprParameters::mass_kg)
      .def_readwrite("inertia_kg_m2", &CdprParameters::inertia_kg_m2)
      .def_readwrite("linear_damping_n_s_per_m", &CdprParameters::linear_damping_n_s_per_m)
      .def_readwrite("angular_damping_n_m_s_per_rad", &CdprParameters::angular_damping_n_m_s_per_rad)
      .def_readwrite("tension_min_n", &CdprParameters::tension_min_n)
      .def_readwrite("tension_max_n", &CdprParameters::tension_max_n)
      .def_readwrite("slider_speed_limit_m_per_s", &CdprParameters::slider_speed_limit_m_per_s);
  py::class_<SimulationConfig>(m, "SimulationConfig")
      .def_readwrite("dynamics_period_s", &SimulationConfig::dynamics_period_s)
      .def_readwrite("control_period_s", &SimulationConfig::control_period_s)
      .def_readwrite("integrator", &SimulationConfig::integrator)
      .def_readwrite("log_period_s", &SimulationConfig::log_period_s);
  py::class_<NoiseConfig>(m, "NoiseConfig").def_readwrite("sigmas", &NoiseConfig::sigmas);
  py::class_<TrajectoryConfig>(m, "TrajectoryConfig")
      .def_readwrite("num_waypoints", &TrajectoryConfig::num_waypoints)
      .def_readwrite("spacing_min_m", &TrajectoryConfig::spacing_min_m)
      .def_readwrite("spacing_max_m", &TrajectoryConfig::spacing_max_m)
      .def_readwrite("peak_speed_m_per_s", &TrajectoryConfig::peak_speed_m_per_s)
      .def_readwrite("kappa_margin", &TrajectoryConfig::kappa_margin)
      .def_readwrite("workspace_margin_m", &TrajectoryConfig::workspace_margin_m)
      .def_readwrite("max_attempts", &TrajectoryConfig::max_attempts);
  py::class_<ComputedTorqueGains>(m, "ComputedTorqueGains")
      .def_readwrite("position_gain_per_s2", &ComputedTorqueGains::position_gain_per_s2)
      .def_readwrite("velocity_gain_per_s", &ComputedTorqueGains::velocity_gain_per_s);
  py::class_<CdprConfig>(m, "CdprConfig", "Everything a configuration file says about the robot and its loop.")
      .def_readwrite("source", &CdprConfig::source)
      .def_readwrite("robot", &CdprConfig::robot)
      .def_readwrite("simulation", &CdprConfig::simulation)
      .def_readwrite("noise", &CdprConfig::noise)
      .def_readwrite("trajectory", &CdprConfig::trajectory)
      .def_readwrite("controller", &CdprConfig::controller);
  m.def("LoadCdprConfig", &LoadCdprConfig, py::arg("path"),
        "Reads the robot's sections of a YAML file; raises ConfigError naming file, line and field.");
}

void BindModel(py::module_& m) {
  py::class_<PoseQuality>(m, "PoseQuality")
      .def_readonly("kappa", &PoseQuality::kappa)
      .def_readonly("lambda_", &PoseQuality::lambda)
      .def_readonly("null_vector", &PoseQuality::null_vector)
      .def_readonly("degenerate", &PoseQuality::degenerate);
  py::class_<CdprModel>(m, "CdprModel", "Geometry, pulling map P (eq. 2), kappa (eq. 4), lambda (eq. 5).")
      .def(py::init<const CdprParameters&>(), py::arg("parameters"))
      .def("parameters", &CdprModel::parameters)
      .def("Anchor", &CdprModel::Anchor, py::arg("cable"), py::arg("slider_m"))
      .def("Anchors", &CdprModel::Anchors, py::arg("sliders_m"))
      .def("CalcCableLengths", &CdprModel::CalcCableLengths, py::arg("pose"), py::arg("sliders_m"))
      .def("CalcPullingMap", &CdprModel::CalcPullingMap, py::arg("pose"), py::arg("sliders_m"))
      .def("CalcPoseQuality", &CdprModel::CalcPoseQuality, py::arg("pose"), py::arg("sliders_m"))
      .def("PlatformInsideFrame", &CdprModel::PlatformInsideFrame, py::arg("pose"))
      .def("SlidersWithinTravel", &CdprModel::SlidersWithinTravel, py::arg("sliders_m"))
      .def("mass_matrix", &CdprModel::mass_matrix)
      .def("damping_matrix", &CdprModel::damping_matrix);
  py::class_<TensionSolution>(m, "TensionSolution")
      .def_readonly("tensions_n", &TensionSolution::tensions_n)
      .def_readonly("feasible", &TensionSolution::feasible);
  py::class_<TensionDistribution>(m, "TensionDistribution")
      .def(py::init<const CdprModel&>(), py::arg("model"))
      .def("Solve", &TensionDistribution::Solve, py::arg("pulling_map"), py::arg("wrench"));
}

void BindBlocks(py::module_& m) {
  py::class_<CdprPlant, LeafSystem>(m, "CdprPlant")
      .def(py::init<const CdprModel&>(), py::arg("model"))
      .def("model", &CdprPlant::model, py::return_value_policy::reference_internal)
      .def(
          "SetPose",
          [](const CdprPlant& plant, Context& context, const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) {
            plant.SetPose(&context, pose, velocity);
          },
          py::arg("context"), py::arg("pose"), py::arg("velocity"));
  py::class_<SliderClamp, LeafSystem>(m, "SliderClamp")
      .def(py::init<double, double, double, double, double>(), py::arg("period_s"), py::arg("speed_min_m_per_s"),
           py::arg("speed_max_m_per_s"), py::arg("travel_min_m"), py::arg("travel_max_m"))
      .def(
          "SetPositions",
          [](const SliderClamp& clamp, Context& context, const Eigen::Vector4d& positions_m) {
            clamp.SetPositions(&context, positions_m);
          },
          py::arg("context"), py::arg("positions_m"));
  py::class_<MeasurementNoise, LeafSystem>(m, "MeasurementNoise")
      .def(py::init<const Eigen::Matrix<double, 6, 1>&, double>(), py::arg("sigmas"), py::arg("sampling_period_s"));
  py::class_<BezierTrajectorySource, LeafSystem>(m, "BezierTrajectorySource")
      .def(py::init<const CdprModel&, const TrajectoryConfig&>(), py::arg("model"), py::arg("config"))
      .def("GetDuration", &BezierTrajectorySource::GetDuration, py::arg("context"));
  py::class_<InputReplay, LeafSystem>(m, "InputReplay")
      .def(py::init<const Eigen::VectorXd&, const Eigen::MatrixXd&>(), py::arg("times_s"), py::arg("commands"));
  py::class_<ComputedTorqueController, LeafSystem>(m, "ComputedTorqueController")
      .def(py::init<const CdprModel&, const ComputedTorqueGains&, double>(), py::arg("model"), py::arg("gains"),
           py::arg("control_period_s"));
}

}  // namespace

void BindCdpr(py::module_& m) {
  BindConfig(m);
  BindModel(m);
  BindBlocks(m);
}

}  // namespace rcdpr::python
