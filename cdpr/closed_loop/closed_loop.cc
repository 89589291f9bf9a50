#include "cdpr/closed_loop/closed_loop.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "diagrams/diagram_builder.h"
#include "systems/primitives/first_order_lag.h"
#include "systems/primitives/multiplexer.h"
#include "systems/primitives/pass_through.h"
#include "systems/primitives/rate_limiter.h"
#include "systems/primitives/saturation.h"

namespace rcdpr::cdpr {

using systems::Context;
using systems::OutputPort;
using systems::System;

namespace {

constexpr int kCables = kNumCables;

// The output of `block` that carries `name`: the port of that name, or else its only output when
// `single_output_allowed` and it has exactly one.
const OutputPort& CommandPort(const System& block, const std::string& name, bool single_output_allowed,
                              const char* role) {
  for (int i = 0; i < block.num_output_ports(); ++i) {
    if (block.get_output_port(i).get_name() == name) return block.get_output_port(i);
  }
  if (single_output_allowed && block.num_output_ports() == 1) return block.get_output_port(0);
  throw std::invalid_argument("ClosedLoop: the " + std::string(role) + " block '" + block.get_name() +
                              "' has no output port '" + name + "'" +
                              (single_output_allowed ? " (nor a single output port)" : ""));
}

// Connects every input port of `block` to the closed-loop signal of the same name.
void ConnectInputs(diagrams::DiagramBuilder* builder, const System& block,
                   const diagrams::DiagramBuilder::Signals& signals, const char* role) {
  try {
    builder->ConnectInputsByName(block, signals);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("ClosedLoop: the " + std::string(role) + " block '" + block.get_name() +
                                "' takes an input that is not a closed-loop signal (" + e.what() + ")");
  }
}

// The robot's blocks of the loop, in the order they are added (the order of their events).
struct RobotBlocks {
  BezierTrajectorySource* trajectory = nullptr;
  CdprPlant* plant = nullptr;
  SliderClamp* clamp = nullptr;
  System* limits = nullptr;
  MeasurementNoise* noise = nullptr;
  // The tensions the cables apply: the limits' output, or the tension actuators'.
  const OutputPort* applied_tensions = nullptr;
  // The sensing delay's registers (null without one).
  const systems::DelayLine* pose_delay = nullptr;
  const systems::DelayLine* velocity_delay = nullptr;
};

// The tension actuators of a true robot unlike its model (RobotDeviations): a delay, a rate limit
// and a first-order lag after the limits, each only when it is set; their output, the applied
// tensions. They start at tension_min, as the model-based controllers' commands do.
const OutputPort& AddTensionActuators(const CdprConfig& config, const OutputPort& commanded,
                                      diagrams::DiagramBuilder* builder) {
  const RobotDeviations& d = config.true_robot;
  const double period_s = config.simulation.dynamics_period_s;
  const Eigen::VectorXd initial = Eigen::VectorXd::Constant(kCables, config.robot.tension_min_n);
  const OutputPort* signal = &commanded;
  const auto chain = [&](const std::string& name, std::unique_ptr<System> block) {
    System* added = builder->AddNamedSystem(name, std::move(block));
    builder->Connect(*signal, added->get_input_port(0));
    signal = &added->get_output_port(0);
  };
  if (d.actuator_delay_s > 0.0) {
    chain("actuator_delay",
          std::make_unique<systems::DelayLine>(period_s, DelaySteps(d.actuator_delay_s, period_s), initial));
  }
  if (d.actuator_rate_limit_n_per_s > 0.0) {
    chain("actuator_rate_limit",
          std::make_unique<systems::RateLimiter>(period_s, d.actuator_rate_limit_n_per_s, initial));
  }
  if (d.actuator_time_constant_s > 0.0) {
    chain("actuator_lag", std::make_unique<systems::FirstOrderLag>(d.actuator_time_constant_s, initial));
  }
  return *signal;
}

// The reference, the plant, the slider clamp, the tension limits and the measurement noise, wired
// to each other; the reference is drawn on the nominal robot (what the controllers know), the
// plant and the clamp are the true robot's, and between them stand the true robot's actuators
// and sensing delay when config.true_robot has them.
RobotBlocks AddRobot(const CdprConfig& config, bool measurement_noise, diagrams::DiagramBuilder* builder) {
  const CdprModel model(config.robot);
  const CdprParameters robot = TrueParameters(config.robot, config.true_robot);
  const SimulationConfig& simulation = config.simulation;
  RobotBlocks blocks;
  blocks.trajectory = builder->AddSystem<BezierTrajectorySource>(model, config.trajectory);
  blocks.plant = config.true_robot.HasElasticCables()
                     ? builder->AddSystem<CdprPlant>(CdprModel(robot), config.true_robot.cables)
                     : builder->AddSystem<CdprPlant>(CdprModel(robot));
  blocks.clamp =
      builder->AddSystem<SliderClamp>(simulation.dynamics_period_s, -robot.slider_speed_limit_m_per_s,
                                      robot.slider_speed_limit_m_per_s, robot.slider_min_m, robot.slider_max_m);
  blocks.limits = builder->AddNamedSystem(
      "tension_limits", std::make_unique<systems::Saturation>(Eigen::VectorXd::Constant(kCables, robot.tension_min_n),
                                                              Eigen::VectorXd::Constant(kCables, robot.tension_max_n)));
  const Eigen::Matrix<double, 6, 1> sigmas =
      measurement_noise ? config.noise.sigmas : Eigen::Matrix<double, 6, 1>::Zero();
  blocks.noise = builder->AddSystem<MeasurementNoise>(sigmas, simulation.control_period_s);
  const OutputPort& actuated = AddTensionActuators(config, blocks.limits->get_output_port(0), builder);
  blocks.applied_tensions = blocks.plant->elastic() ? &blocks.plant->GetOutputPort("cable_tensions") : &actuated;
  const OutputPort* pose = &blocks.plant->GetOutputPort("pose");
  const OutputPort* velocity = &blocks.plant->GetOutputPort("velocity");
  if (config.true_robot.HasMeasurementDelay()) {
    const int steps = DelaySteps(config.true_robot.measurement_delay_s, simulation.dynamics_period_s);
    const auto* pose_delay = builder->AddNamedSystem(
        "pose_delay",
        std::make_unique<systems::DelayLine>(simulation.dynamics_period_s, steps, Eigen::Vector3d::Zero()));
    const auto* velocity_delay = builder->AddNamedSystem(
        "velocity_delay",
        std::make_unique<systems::DelayLine>(simulation.dynamics_period_s, steps, Eigen::Vector3d::Zero()));
    builder->Connect(*pose, pose_delay->get_input_port(0));
    builder->Connect(*velocity, velocity_delay->get_input_port(0));
    pose = &pose_delay->get_output_port(0);
    velocity = &velocity_delay->get_output_port(0);
    blocks.pose_delay = pose_delay;
    blocks.velocity_delay = velocity_delay;
  }
  builder->Connect(*pose, blocks.noise->GetInputPort("pose"));
  builder->Connect(*velocity, blocks.noise->GetInputPort("velocity"));
  builder->Connect(blocks.clamp->get_output_port(0), blocks.plant->GetInputPort("sliders"));
  builder->Connect(actuated, blocks.plant->GetInputPort("tensions"));
  return blocks;
}

// What a controller block may read, by name.
diagrams::DiagramBuilder::Signals ControllerSignals(const RobotBlocks& robot) {
  return {{"desired_pose", &robot.trajectory->GetOutputPort("pose")},
          {"desired_velocity", &robot.trajectory->GetOutputPort("velocity")},
          {"desired_acceleration", &robot.trajectory->GetOutputPort("acceleration")},
          {"measured_pose", &robot.noise->GetOutputPort("measured_pose")},
          {"measured_velocity", &robot.noise->GetOutputPort("measured_velocity")},
          {"realized_sliders", &robot.clamp->get_output_port(0)},
          {"realized_tensions", robot.applied_tensions}};
}

// The controller slots: their blocks (null for a slot left to a diagram input; one block in both
// for a combined block) and the outputs that command the sliders and the tensions.
struct ControllerSlots {
  System* slider_block = nullptr;
  System* tension_block = nullptr;
  const OutputPort* slider_command = nullptr;
  const OutputPort* tension_command = nullptr;
};

// A pass-through exported as the input `name`: an empty slot's command.
const OutputPort& ExportedCommand(const std::string& name, diagrams::DiagramBuilder* builder) {
  auto* pass = builder->AddNamedSystem(name, std::make_unique<systems::PassThrough>(kCables));
  builder->ExportInput(pass->get_input_port(0), name);
  return pass->get_output_port(0);
}

ControllerSlots AddControllers(ControllerBlocks blocks, diagrams::DiagramBuilder* builder) {
  ControllerSlots slots;
  if (blocks.combined != nullptr) {
    if (blocks.slider != nullptr || blocks.tension != nullptr) {
      throw std::invalid_argument(
          "ClosedLoop: a combined block takes the place of both the slider and the tension block");
    }
    slots.slider_block = slots.tension_block = builder->AddSystem(std::move(blocks.combined));
    slots.slider_command = &CommandPort(*slots.slider_block, "slider_command", false, "combined");
    slots.tension_command = &CommandPort(*slots.slider_block, "tension_command", false, "combined");
  }
  if (blocks.slider != nullptr) {
    slots.slider_block = builder->AddSystem(std::move(blocks.slider));
    slots.slider_command = &CommandPort(*slots.slider_block, "slider_command", true, "slider");
  } else if (slots.slider_command == nullptr) {
    slots.slider_command = &ExportedCommand("slider_command", builder);
  }
  if (blocks.tension != nullptr) {
    slots.tension_block = builder->AddSystem(std::move(blocks.tension));
    slots.tension_command = &CommandPort(*slots.tension_block, "tension_command", true, "tension");
  } else if (slots.tension_command == nullptr) {
    slots.tension_command = &ExportedCommand("tension_command", builder);
  }
  return slots;
}

// The commands into the clamp and the limits, the blocks' inputs from the signals of their names
// (a tension block may read the slider command too, which joins `signals`).
void ConnectControllers(const ControllerSlots& slots, const RobotBlocks& robot,
                        diagrams::DiagramBuilder::Signals* signals, diagrams::DiagramBuilder* builder) {
  builder->Connect(*slots.slider_command, robot.clamp->get_input_port(0));
  builder->Connect(*slots.tension_command, robot.limits->get_input_port(0));
  System* slider = slots.slider_block;
  System* tension = slots.tension_block;
  if (slider != nullptr && slider != tension) ConnectInputs(builder, *slider, *signals, "slider");
  if (slider != nullptr && slider == tension) ConnectInputs(builder, *slider, *signals, "combined");
  (*signals)["slider_command"] = slots.slider_command;
  if (tension != nullptr && tension != slider) ConnectInputs(builder, *tension, *signals, "tension");
}

// The log: the signals of the log's columns, multiplexed into a sink sampled every log period.
const systems::VectorLogSink* AddLog(const diagrams::DiagramBuilder::Signals& signals, const CdprConfig& config,
                                     double expected_duration_s, diagrams::DiagramBuilder* builder) {
  const std::vector<std::string> logged = {
      "desired_pose",      "desired_velocity", "pose",           "velocity",    "measured_pose", "measured_velocity",
      "realized_tensions", "realized_sliders", "slider_command", "pose_quality"};
  std::vector<int> sizes;
  for (const auto& name : logged) sizes.push_back(signals.at(name)->size());
  auto* mux = builder->AddNamedSystem("log_signals", std::make_unique<systems::Multiplexer>(sizes));
  for (std::size_t i = 0; i < logged.size(); ++i) builder->Connect(*signals.at(logged[i]), mux->get_input_port(i));
  const double period_s = config.simulation.log_period_s;
  auto* log =
      builder->AddSystem<systems::VectorLogSink>(static_cast<int>(ClosedLoop::LogColumnNames().size()), period_s,
                                                 static_cast<int>(expected_duration_s / period_s) + 2);
  builder->Connect(*mux, *log);
  return log;
}

}  // namespace

const std::vector<std::string>& ClosedLoop::LogColumnNames() {
  static const std::vector<std::string> names = {
      "x_d",  "y_d", "phi_d", "vx_d",  "vy_d",    "wphi_d",  "x",       "y",       "phi",   "vx",    "vy",
      "wphi", "x_m", "y_m",   "phi_m", "vx_m",    "vy_m",    "wphi_m",  "tau1",    "tau2",  "tau3",  "tau4",
      "ls1",  "ls2", "ls3",   "ls4",   "ls_cmd1", "ls_cmd2", "ls_cmd3", "ls_cmd4", "kappa", "lambda"};
  return names;
}

int ClosedLoop::LogRow(const std::string& column) {
  const auto& names = LogColumnNames();
  const auto found = std::find(names.begin(), names.end(), column);
  if (found == names.end()) throw std::invalid_argument("ClosedLoop::LogRow: no log column '" + column + "'");
  return static_cast<int>(found - names.begin());
}

ClosedLoop::ClosedLoop(const CdprConfig& config, ControllerBlocks blocks, const ClosedLoopOptions& options)
    : config_(config), model_(config.robot) {
  if (const std::string problem = FindIntegratorProblem(config); !problem.empty()) {
    throw std::invalid_argument("ClosedLoop: " + problem);
  }
  diagrams::DiagramBuilder builder;
  const RobotBlocks robot = AddRobot(config, options.measurement_noise, &builder);
  trajectory_ = robot.trajectory;
  plant_ = robot.plant;
  pose_delay_ = robot.pose_delay;
  velocity_delay_ = robot.velocity_delay;
  clamp_ = robot.clamp;
  tension_limits_ = robot.limits;
  diagrams::DiagramBuilder::Signals signals = ControllerSignals(robot);
  const ControllerSlots slots = AddControllers(std::move(blocks), &builder);
  ConnectControllers(slots, robot, &signals, &builder);
  slider_block_ = slots.slider_block;
  tension_block_ = slots.tension_block;

  signals["pose"] = &plant_->GetOutputPort("pose");
  signals["velocity"] = &plant_->GetOutputPort("velocity");
  signals["pose_quality"] = &plant_->GetOutputPort("pose_quality");
  for (const auto& [name, port] : signals) builder.ExportOutput(*port, name);
  if (options.log) log_ = AddLog(signals, config, options.expected_duration_s, &builder);
  diagram_ = builder.Build("closed_loop");
  diagram_view_ = diagram_.get();
}

const Context& ClosedLoop::Find(const System& subsystem, const Context& context) const {
  return diagram_view_->GetSubsystemContext(subsystem, context);
}

void ClosedLoop::PrepareEpisode(Context* context, std::uint64_t seed, const Eigen::Vector4d& initial_sliders_m) const {
  if (context == nullptr) throw std::invalid_argument("ClosedLoop::PrepareEpisode: context is null");
  diagram_view_->ValidateContext(*context, "ClosedLoop::PrepareEpisode");
  context->SetRandomSeed(seed);
  const Eigen::Vector3d start = trajectory_->GetTrajectory(Find(*trajectory_, *context)).Evaluate(0.0).pose;
  plant_->SetPose(&diagram_view_->GetMutableSubsystemContext(*plant_, context), start, Eigen::Vector3d::Zero());
  clamp_->SetPositions(&diagram_view_->GetMutableSubsystemContext(*clamp_, context), initial_sliders_m);
  // Elastic cables start at rest pulling tension_min, where the controllers' commands start.
  if (plant_->elastic()) {
    plant_->SetCablesAtRest(&diagram_view_->GetMutableSubsystemContext(*plant_, context), initial_sliders_m,
                            model_.parameters().tension_min_n);
  }
  if (pose_delay_ != nullptr) {
    pose_delay_->SetRegister(&diagram_view_->GetMutableSubsystemContext(*pose_delay_, context), start);
    velocity_delay_->SetRegister(&diagram_view_->GetMutableSubsystemContext(*velocity_delay_, context),
                                 Eigen::Vector3d::Zero());
  }
  if (log_ != nullptr) log_->GetMutableLog(Find(*log_, *context)).Clear();
}

double ClosedLoop::GetDuration(const Context& context) const {
  return trajectory_->GetDuration(Find(*trajectory_, context));
}

const systems::VectorLog& ClosedLoop::GetLog(const Context& context) const {
  if (log_ == nullptr) throw std::logic_error("ClosedLoop::GetLog: this closed loop was built without a log");
  return log_->GetLog(Find(*log_, context));
}

}  // namespace rcdpr::cdpr
