// The rCDPR closed loop wired by hand from the library's blocks, as one would to change its
// structure (cdpr::ClosedLoop does the same wiring): a seeded Bezier reference, computed torque
// with the sliders fixed at 0, the tension limits, the slider clamp of eq. (1), the plant of
// eq. (2) and measurement noise. Prints the tracking error; exits 1 if it is not below 1.5 mm.
//   build/release/examples/cdpr_by_hand [CONFIG.yaml]
#include <cmath>
#include <cstdio>
#include <string>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "cdpr/blocks/cdpr_plant.h"
#include "cdpr/blocks/measurement_noise.h"
#include "cdpr/blocks/slider_clamp.h"
#include "cdpr/config/cdpr_config.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/multiplexer.h"
#include "systems/primitives/saturation.h"
#include "systems/primitives/vector_log_sink.h"

using namespace rcdpr;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(RCDPR_SOURCE_DIR) + "/examples/config/default.yaml";
  const cdpr::CdprConfig config = cdpr::LoadCdprConfig(path);
  const cdpr::CdprModel model(config.robot);
  const auto& robot = config.robot;
  const double control_period_s = config.simulation.control_period_s;

  diagrams::DiagramBuilder builder;
  auto* reference = builder.AddSystem<cdpr::BezierTrajectorySource>(model, config.trajectory);
  auto* plant = builder.AddSystem<cdpr::CdprPlant>(model);
  auto* clamp =
      builder.AddSystem<cdpr::SliderClamp>(config.simulation.dynamics_period_s, -robot.slider_speed_limit_m_per_s,
                                           robot.slider_speed_limit_m_per_s, robot.slider_min_m, robot.slider_max_m);
  auto* limits = builder.AddNamedSystem(
      "tension_limits", std::make_unique<systems::Saturation>(Eigen::VectorXd::Constant(4, robot.tension_min_n),
                                                              Eigen::VectorXd::Constant(4, robot.tension_max_n)));
  auto* noise = builder.AddSystem<cdpr::MeasurementNoise>(config.noise.sigmas, control_period_s);
  auto* sliders =
      builder.AddNamedSystem("fixed_sliders", std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero()));
  auto* controller = builder.AddSystem<cdpr::ComputedTorqueController>(model, config.controller, control_period_s);
  auto* log = builder.AddSystem<systems::VectorLogSink>(6, config.simulation.log_period_s);

  // Commands through the slider clamp and the tension limits to the plant; its state measured.
  builder.Connect(*sliders, *clamp);
  builder.Connect(*controller, *limits);
  builder.Connect(*clamp, plant->GetInputPort("sliders"));
  builder.Connect(*limits, plant->GetInputPort("tensions"));
  builder.Connect(plant->GetOutputPort("pose"), noise->GetInputPort("pose"));
  builder.Connect(plant->GetOutputPort("velocity"), noise->GetInputPort("velocity"));
  // The controller takes its inputs by name from the loop's signals.
  builder.ConnectInputsByName(*controller, {{"desired_pose", &reference->GetOutputPort("pose")},
                                            {"desired_velocity", &reference->GetOutputPort("velocity")},
                                            {"desired_acceleration", &reference->GetOutputPort("acceleration")},
                                            {"measured_pose", &noise->GetOutputPort("measured_pose")},
                                            {"measured_velocity", &noise->GetOutputPort("measured_velocity")},
                                            {"realized_sliders", &clamp->get_output_port(0)}});
  // Log the desired and the true pose.
  auto* both = builder.AddNamedSystem("log_signals", std::make_unique<systems::Multiplexer>(std::vector<int>{3, 3}));
  builder.Connect(reference->GetOutputPort("pose"), both->get_input_port(0));
  builder.Connect(plant->GetOutputPort("pose"), both->get_input_port(1));
  builder.Connect(*both, *log);
  auto diagram = builder.Build("cdpr_by_hand");

  systems::Simulator simulator(*diagram, nullptr, config.simulation.integrator);
  systems::Context& context = simulator.get_mutable_context();
  context.SetRandomSeed(1);  // draws the reference and the noise
  const systems::Context& reference_context = diagram->GetSubsystemContext(*reference, context);
  const Eigen::Vector3d start = reference->GetTrajectory(reference_context).Evaluate(0.0).pose;
  plant->SetPose(&diagram->GetMutableSubsystemContext(*plant, &context), start, Eigen::Vector3d::Zero());
  simulator.AdvanceTo(reference->GetDuration(reference_context));

  const systems::VectorLog& samples = log->GetLog(diagram->GetSubsystemContext(*log, context));
  double squared_sum = 0.0;
  for (int k = 0; k < samples.num_samples(); ++k) {
    const auto sample = samples.data().col(k);
    squared_sum += (sample.segment<2>(3) - sample.head<2>()).squaredNorm();
  }
  const double rmse_mm = 1e3 * std::sqrt(squared_sum / samples.num_samples());
  std::printf("%d samples over %.2f s, position RMSE %.3f mm\n", samples.num_samples(),
              simulator.get_context().get_time(), rmse_mm);
  return rmse_mm < 1.5 ? 0 : 1;
}
