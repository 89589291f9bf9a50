#include "cdpr/closed_loop/closed_loop.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "diagrams/diagram_builder.h"
#include "systems/primitives/multiplexer.h"
#include "systems/primitives/pass_through.h"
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
void ConnectInputs(diagrams::DiagramBuilder* builder, const System& block, const diagrams::DiagramBuilder::Signals& signals,
                   const char* role) {
  try {
    builder->ConnectInputsByName(block, signals);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("ClosedLoop: the " + std::string(role) + " block '" + block.get_name() +
                                "' takes an input that is not a closed-loop signal (" + e.what() + ")");
  }
}

}  // namespace

const std::vector<std::string>& ClosedLoop::LogColumnNames() {
  static const std::vector<std::string> names = {
      "x_d", "y_d", "phi_d", "vx_d", "vy_d", "wphi_d", "x", "y", "phi", "vx", "vy", "wphi",
      "x_m", "y_m", "phi_m", "vx_m", "vy_m", "wphi_m", "tau1", "tau2", "tau3", "tau4", "ls1", "ls2",
      "ls3", "ls4", "ls_cmd1", "ls_cmd2", "ls_cmd3", "ls_cmd4", "kappa", "lambda"};
  return names;
}

int ClosedLoop::LogRow(const std::string& column) {
  const auto& names = LogColumnNames();
  const auto found = std::find(names.begin(), names.end(), column);
  if (found == names.end()) throw std::invalid_argument("ClosedLoop::LogRow: no log column '" + column + "'");
  return static_cast<int>(found - names.begin());
}

ClosedLoop::ClosedLoop(const CdprConfig& config, ControllerBlocks blocks, const ClosedLoopOptions& options)
    : config_(config) {
  const CdprModel model(config.robot);
  const auto& robot = config.robot;
  const auto& simulation = config.simulation;
  diagrams::DiagramBuilder builder;
  trajectory_ = builder.AddSystem<BezierTrajectorySource>(model, config.trajectory);
  plant_ = builder.AddSystem<CdprPlant>(model);
  clamp_ = builder.AddSystem<SliderClamp>(simulation.dynamics_period_s, -robot.slider_speed_limit_m_per_s,
                                                   robot.slider_speed_limit_m_per_s, robot.slider_min_m,
                                                   robot.slider_max_m);
  auto* limits = builder.AddNamedSystem(
      "tension_limits", std::make_unique<systems::Saturation>(Eigen::VectorXd::Constant(kCables, robot.tension_min_n),
                                                              Eigen::VectorXd::Constant(kCables, robot.tension_max_n)));
  tension_limits_ = limits;
  const Eigen::Matrix<double, 6, 1> sigmas =
      options.measurement_noise ? config.noise.sigmas : Eigen::Matrix<double, 6, 1>::Zero();
  auto* noise = builder.AddSystem<MeasurementNoise>(sigmas, simulation.control_period_s);
  builder.Connect(plant_->GetOutputPort("pose"), noise->GetInputPort("pose"));
  builder.Connect(plant_->GetOutputPort("velocity"), noise->GetInputPort("velocity"));
  builder.Connect(clamp_->get_output_port(0), plant_->GetInputPort("sliders"));
  builder.Connect(limits->get_output_port(0), plant_->GetInputPort("tensions"));

  diagrams::DiagramBuilder::Signals signals = {
      {"desired_pose", &trajectory_->GetOutputPort("pose")},
      {"desired_velocity", &trajectory_->GetOutputPort("velocity")},
      {"desired_acceleration", &trajectory_->GetOutputPort("acceleration")},
      {"measured_pose", &noise->GetOutputPort("measured_pose")},
      {"measured_velocity", &noise->GetOutputPort("measured_velocity")},
      {"realized_sliders", &clamp_->get_output_port(0)},
      {"realized_tensions", &limits->get_output_port(0)}};

  auto exported_command = [&builder](const std::string& name) -> const OutputPort& {
    auto* pass = builder.AddNamedSystem(name, std::make_unique<systems::PassThrough>(kCables));
    builder.ExportInput(pass->get_input_port(0), name);
    return pass->get_output_port(0);
  };
  const OutputPort* slider_command = nullptr;
  const OutputPort* tension_command = nullptr;
  System* slider_block = nullptr;
  System* tension_block = nullptr;
  if (blocks.combined != nullptr) {
    if (blocks.slider != nullptr || blocks.tension != nullptr) {
      throw std::invalid_argument("ClosedLoop: a combined block takes the place of both the slider and the tension block");
    }
    slider_block = tension_block = builder.AddSystem(std::move(blocks.combined));
    slider_command = &CommandPort(*slider_block, "slider_command", false, "combined");
    tension_command = &CommandPort(*slider_block, "tension_command", false, "combined");
  }
  if (blocks.slider != nullptr) {
    slider_block = builder.AddSystem(std::move(blocks.slider));
    slider_command = &CommandPort(*slider_block, "slider_command", true, "slider");
  } else if (slider_command == nullptr) {
    slider_command = &exported_command("slider_command");
  }
  if (blocks.tension != nullptr) {
    tension_block = builder.AddSystem(std::move(blocks.tension));
    tension_command = &CommandPort(*tension_block, "tension_command", true, "tension");
  } else if (tension_command == nullptr) {
    tension_command = &exported_command("tension_command");
  }
  builder.Connect(*slider_command, clamp_->get_input_port(0));
  builder.Connect(*tension_command, limits->get_input_port(0));
  if (slider_block != nullptr && slider_block != tension_block) ConnectInputs(&builder, *slider_block, signals, "slider");
  if (slider_block != nullptr && slider_block == tension_block) ConnectInputs(&builder, *slider_block, signals, "combined");
  signals["slider_command"] = slider_command;
  if (tension_block != nullptr && tension_block != slider_block) ConnectInputs(&builder, *tension_block, signals, "tension");
  slider_block_ = slider_block;
  tension_block_ = tension_block;

  signals["pose"] = &plant_->GetOutputPort("pose");
  signals["velocity"] = &plant_->GetOutputPort("velocity");
  signals["pose_quality"] = &plant_->GetOutputPort("pose_quality");
  for (const auto& [name, port] : signals) builder.ExportOutput(*port, name);

  if (options.log) {
    const std::vector<std::string> logged = {"desired_pose",      "desired_velocity", "pose",           "velocity",
                                             "measured_pose",     "measured_velocity", "realized_tensions",
                                             "realized_sliders", "slider_command",   "pose_quality"};
    std::vector<int> sizes;
    for (const auto& name : logged) sizes.push_back(signals.at(name)->size());
    auto* mux = builder.AddNamedSystem("log_signals", std::make_unique<systems::Multiplexer>(sizes));
    for (std::size_t i = 0; i < logged.size(); ++i) builder.Connect(*signals.at(logged[i]), mux->get_input_port(i));
    log_ = builder.AddSystem<systems::VectorLogSink>(static_cast<int>(LogColumnNames().size()), simulation.log_period_s,
                                                     static_cast<int>(options.expected_duration_s / simulation.log_period_s) + 2);
    builder.Connect(*mux, *log_);
  }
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
