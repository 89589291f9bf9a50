#include "cdpr/learning/cdpr_environment.h"

#include <cmath>
#include <stdexcept>

#include "cdpr/learning/observation_block.h"
#include "cdpr/learning/reward_block.h"
#include "diagrams/diagram_builder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/port_switch.h"
#include "systems/primitives/zero_order_hold.h"

namespace rcdpr::cdpr {

using systems::System;

Agent ParseAgent(const std::string& name) {
  if (name == "tau") return Agent::kTau;
  if (name == "end-to-end") return Agent::kEndToEnd;
  if (name == "slider") return Agent::kSlider;
  if (name == "tension") return Agent::kTension;
  throw std::invalid_argument("ParseAgent: unknown agent '" + name + "' (expected tau, end-to-end, slider or tension)");
}

std::string AgentName(Agent agent) {
  switch (agent) {
    case Agent::kTau: return "tau";
    case Agent::kEndToEnd: return "end-to-end";
    case Agent::kSlider: return "slider";
    case Agent::kTension: return "tension";
  }
  throw std::logic_error("AgentName: unhandled agent");
}

RewardKind RewardOf(Agent agent) {
  switch (agent) {
    case Agent::kTau: return RewardKind::kTensionsOnly;
    case Agent::kEndToEnd: return RewardKind::kEndToEnd;
    case Agent::kSlider: return RewardKind::kSlider;
    case Agent::kTension: return RewardKind::kTension;
  }
  throw std::logic_error("RewardOf: unhandled agent");
}

int ActionSizeOf(Agent agent) { return agent == Agent::kEndToEnd ? 8 : 4; }

std::vector<PolicyBlock::ActionOutput> ActionOutputsOf(Agent agent) {
  switch (agent) {
    case Agent::kTau:
    case Agent::kTension: return {{"tension_command", 0, 4}};
    case Agent::kSlider: return {{"slider_command", 0, 4}};
    case Agent::kEndToEnd: return {{"slider_command", 0, 4}, {"tension_command", 4, 4}};
  }
  throw std::logic_error("ActionOutputsOf: unhandled agent");
}

namespace {

bool LearnsSliders(Agent agent) { return agent == Agent::kEndToEnd || agent == Agent::kSlider; }
bool LearnsTensions(Agent agent) { return agent != Agent::kSlider; }

// The blocks of the closed loop that `spec.agent` does not learn (taken from `spec`); its own
// slots stay empty, to be fed by the action.
ControllerBlocks FixedBlocks(CdprEnvironmentSpec* spec) {
  ControllerBlocks blocks;
  if (spec->agent == Agent::kTau) {
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.slider->set_name("fixed_sliders");
  } else if (spec->agent == Agent::kTension) {
    if (spec->slider_block == nullptr) {
      throw std::invalid_argument("MakeCdprEnvironment: agent 'tension' needs a slider block");
    }
    blocks.slider = std::move(spec->slider_block);
  }
  if (spec->agent == Agent::kSlider) {
    if (spec->tension_block == nullptr || spec->prior_block == nullptr) {
      throw std::invalid_argument("MakeCdprEnvironment: agent 'slider' needs a tension block and a prior block");
    }
    blocks.tension = std::move(spec->tension_block);
  }
  return blocks;
}

// Connects each input of `block` to the closed loop's output of the same name, but `skipped`.
void ConnectByName(const diagrams::Diagram& closed_loop, const System& block, diagrams::DiagramBuilder* builder,
                   const std::string& skipped = "") {
  for (int i = 0; i < block.num_input_ports(); ++i) {
    const systems::InputPort& input = block.get_input_port(i);
    if (input.get_name() != skipped) builder->Connect(closed_loop.GetOutputPort(input.get_name()), input);
  }
}

// The action bounds in a_t's order: the rail travel for sliders, the tension limits for tensions.
void CalcActionBounds(Agent agent, const CdprParameters& robot, Eigen::VectorXd* low, Eigen::VectorXd* high) {
  const auto append = [low, high](double lower, double upper) {
    const Eigen::Index n = low->size();
    low->conservativeResize(n + 4);
    high->conservativeResize(n + 4);
    low->tail(4).setConstant(lower);
    high->tail(4).setConstant(upper);
  };
  if (LearnsSliders(agent)) append(robot.slider_min_m, robot.slider_max_m);
  if (LearnsTensions(agent)) append(robot.tension_min_n, robot.tension_max_n);
}

// The input "action" and its path to the agent's slots of the closed loop. It reaches them through
// a hold sampled at each control instant, exactly as a periodic controller block's output does:
// updates due at the same instant (the slider clamp) still see the previous action, so a trained
// policy deployed as a PolicyBlock reproduces its training rollouts bit for bit. With a teacher, a
// switch between the held action and the teacher's command feeds the slot, its selection held like
// the action, so that at each control instant the signals still show what drove the last step.
void AddActionInput(Agent agent, double control_period_s, const Eigen::VectorXd& initial_action,
                    const diagrams::Diagram& closed_loop, std::unique_ptr<System> teacher,
                    diagrams::DiagramBuilder* builder) {
  auto* hold = builder->AddNamedSystem("action_hold",
                                       std::make_unique<systems::ZeroOrderHold>(control_period_s, initial_action));
  builder->ExportInput(hold->get_input_port(0), "action");
  if (LearnsSliders(agent) && LearnsTensions(agent)) {
    if (teacher != nullptr) throw std::invalid_argument("MakeCdprEnvironment: agent 'end-to-end' takes no teacher");
    auto* split =
        builder->AddNamedSystem("action_split", std::make_unique<systems::Demultiplexer>(std::vector<int>{4, 4}));
    builder->Connect(*hold, *split);
    builder->Connect(split->get_output_port(0), closed_loop.GetInputPort("slider_command"));
    builder->Connect(split->get_output_port(1), closed_loop.GetInputPort("tension_command"));
    return;
  }
  const systems::InputPort& slot =
      closed_loop.GetInputPort(LearnsSliders(agent) ? "slider_command" : "tension_command");
  if (teacher == nullptr) {
    builder->Connect(hold->get_output_port(0), slot);
    return;
  }
  if (teacher->num_output_ports() < 1 || teacher->get_output_port(0).size() != 4) {
    throw std::invalid_argument("MakeCdprEnvironment: the teacher '" + teacher->get_name() +
                                "' must have a 4-vector first output, the slot's command");
  }
  System* teacher_block = builder->AddSystem(std::move(teacher));
  ConnectByName(closed_loop, *teacher_block, builder);
  auto* select =
      builder->AddNamedSystem("use_teacher_hold", std::make_unique<systems::ZeroOrderHold>(control_period_s, 1));
  builder->ExportInput(select->get_input_port(0), "use_teacher");
  auto* mix = builder->AddNamedSystem("teacher_switch", std::make_unique<systems::PortSwitch>(4));
  builder->Connect(hold->get_output_port(0), mix->GetInputPort("u0"));
  builder->Connect(teacher_block->get_output_port(0), mix->GetInputPort("u1"));
  builder->Connect(select->get_output_port(0), mix->GetInputPort("select"));
  builder->Connect(mix->get_output_port(0), slot);
  builder->ExportOutput(teacher_block->get_output_port(0), "teacher_action");
}

// The episode's hooks: reset (the reference of the seed, the initial sliders), termination (the
// platform outside the frame, the position error above the bound, a non-finite pose), truncation
// when the reference ends, the termination reward, and the tracking statistics after each step.
learning::DiagramEnv::Hooks MakeEpisodeHooks(const CdprConfig& config, const CdprEnvironmentSpec& spec,
                                             const std::shared_ptr<ClosedLoop>& loop,
                                             const diagrams::Diagram* closed_loop,
                                             const std::shared_ptr<EpisodeTracking>& tracking) {
  const double period_s = config.simulation.control_period_s;
  const double side_m = config.robot.frame_side_m;
  const double max_error_m = spec.max_position_error_m;
  // Resolved once: the hooks run every step.
  const systems::OutputPort* pose_port = &closed_loop->GetOutputPort("pose");
  const systems::OutputPort* desired_port = &closed_loop->GetOutputPort("desired_pose");
  learning::DiagramEnv::Hooks hooks;
  hooks.reset = [loop, closed_loop, tracking, period_s, initial = spec.initial_sliders, on_reset = spec.on_reset](
                    const diagrams::Diagram& environment, systems::Context* root, std::uint64_t seed) {
    tracking->squared_error_sum_m2 = 0.0;
    tracking->squared_orientation_error_sum_rad2 = 0.0;
    tracking->steps = 0;
    systems::Context& context = environment.GetMutableSubsystemContext(*closed_loop, root);
    loop->PrepareEpisode(&context, seed, Eigen::Vector4d::Zero());
    Eigen::Vector4d sliders = Eigen::Vector4d::Zero();
    if (initial) {
      const auto& trajectory = loop->trajectory();
      const Eigen::Vector3d start =
          trajectory.GetTrajectory(closed_loop->GetSubsystemContext(trajectory, context)).Evaluate(0.0).pose;
      sliders = initial(start);
      loop->PrepareEpisode(&context, seed, sliders);
    }
    tracking->reference_steps = static_cast<int>(std::ceil(loop->GetDuration(context) / period_s - 1e-9));
    if (on_reset) on_reset(environment, root, sliders);
  };
  hooks.terminated = [closed_loop, pose_port, desired_port, side_m, max_error_m](const diagrams::Diagram& environment,
                                                                                 const systems::Context& root) {
    const systems::Context& context = environment.GetSubsystemContext(*closed_loop, root);
    const Eigen::Vector3d pose = pose_port->Eval(context);
    const Eigen::Vector3d desired = desired_port->Eval(context);
    const bool outside = pose[0] < 0.0 || pose[1] < 0.0 || pose[0] > side_m || pose[1] > side_m;
    return outside || (desired - pose).head<2>().norm() > max_error_m || !pose.allFinite();
  };
  hooks.truncated = [tracking](const diagrams::Diagram&, const systems::Context&, int steps) {
    return steps >= tracking->reference_steps;
  };
  hooks.termination_reward = [tracking, per_step = spec.termination_reward_per_step](
                                 const diagrams::Diagram&, const systems::Context&, int steps) {
    return per_step * std::max(0, tracking->reference_steps - steps);
  };
  hooks.after_step = [closed_loop, pose_port, desired_port, tracking](const diagrams::Diagram& environment,
                                                                      const systems::Context& root) {
    const systems::Context& context = environment.GetSubsystemContext(*closed_loop, root);
    const Eigen::Vector3d error = desired_port->Eval(context) - pose_port->Eval(context);
    const double squared_error = error.head<2>().squaredNorm(), squared_orientation_error = error[2] * error[2];
    tracking->squared_error_sum_m2 += squared_error;
    tracking->squared_orientation_error_sum_rad2 += squared_orientation_error;
    ++tracking->steps;
    tracking->lifetime_squared_error_sum_m2.Add(squared_error);
    tracking->lifetime_squared_orientation_error_sum_rad2.Add(squared_orientation_error);
    ++tracking->lifetime_steps;
  };
  return hooks;
}

}  // namespace

CdprEnvironment MakeCdprEnvironment(const CdprConfig& config, CdprEnvironmentSpec spec) {
  const CdprParameters& robot = config.robot;
  ClosedLoopOptions options;
  options.measurement_noise = spec.measurement_noise;
  options.log = false;
  auto loop = std::make_shared<ClosedLoop>(config, FixedBlocks(&spec), options);

  diagrams::DiagramBuilder builder;
  const diagrams::Diagram* closed_loop = builder.AddSystem(loop->ReleaseDiagram());
  auto* observation = builder.AddSystem<ObservationBlock>(
      loop->model(),
      MakeObservationScaling(robot, config.trajectory.peak_speed_m_per_s, spec.scales, spec.observation));
  ConnectByName(*closed_loop, *observation, &builder);
  auto* reward = builder.AddSystem<RewardBlock>(
      RewardOf(spec.agent), spec.weights, MakeRewardScales(robot, spec.scales, spec.pose_error), robot.tension_min_n);
  ConnectByName(*closed_loop, *reward, &builder, "slider_prior");
  if (spec.agent == Agent::kSlider) {
    System* prior = builder.AddSystem(std::move(spec.prior_block));
    builder.Connect(closed_loop->GetOutputPort("desired_pose"), prior->GetInputPort("desired_pose"));
    builder.Connect(prior->get_output_port(0), reward->GetInputPort("slider_prior"));
  }
  Eigen::VectorXd low, high;
  CalcActionBounds(spec.agent, robot, &low, &high);
  const bool has_teacher = spec.teacher_block != nullptr;
  AddActionInput(spec.agent, config.simulation.control_period_s, 0.5 * (low + high), *closed_loop,
                 std::move(spec.teacher_block), &builder);
  builder.ExportOutput(observation->get_output_port(0), "observation");
  builder.ExportOutput(reward->get_output_port(0), "reward");
  auto environment = builder.Build("environment_" + AgentName(spec.agent));

  auto tracking = std::make_shared<EpisodeTracking>();
  learning::DiagramEnv::Hooks hooks = MakeEpisodeHooks(config, spec, loop, closed_loop, tracking);
  auto env = std::make_unique<learning::DiagramEnv>(std::move(environment), config.simulation.control_period_s,
                                                    config.simulation.integrator, low, high, std::move(hooks));
  if (has_teacher) env->FixInput("use_teacher", Eigen::VectorXd::Zero(1));
  return {std::move(env), tracking};
}

}  // namespace rcdpr::cdpr
