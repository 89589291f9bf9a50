#include "cdpr/learning/cdpr_environment.h"

#include <cmath>
#include <stdexcept>

#include "diagrams/diagram_builder.h"
#include "cdpr/learning/observation_block.h"
#include "cdpr/learning/reward_block.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/demultiplexer.h"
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
    case Agent::kTension:
      return {{"tension_command", 0, 4}};
    case Agent::kSlider:
      return {{"slider_command", 0, 4}};
    case Agent::kEndToEnd:
      return {{"slider_command", 0, 4}, {"tension_command", 4, 4}};
  }
  throw std::logic_error("ActionOutputsOf: unhandled agent");
}

CdprEnvironment MakeCdprEnvironment(const CdprConfig& config, CdprEnvironmentSpec spec) {
  const auto& robot = config.robot;
  const std::string agent = AgentName(spec.agent);
  const bool learns_sliders = spec.agent == Agent::kEndToEnd || spec.agent == Agent::kSlider;
  const bool learns_tensions = spec.agent != Agent::kSlider;
  ControllerBlocks blocks;
  if (spec.agent == Agent::kTau) {
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.slider->set_name("fixed_sliders");
  } else if (spec.agent == Agent::kTension) {
    if (spec.slider_block == nullptr) throw std::invalid_argument("MakeCdprEnvironment: agent 'tension' needs a slider block");
    blocks.slider = std::move(spec.slider_block);
  }
  if (spec.agent == Agent::kSlider) {
    if (spec.tension_block == nullptr || spec.prior_block == nullptr) {
      throw std::invalid_argument("MakeCdprEnvironment: agent 'slider' needs a tension block and a prior block");
    }
    blocks.tension = std::move(spec.tension_block);
  }
  ClosedLoopOptions options;
  options.measurement_noise = spec.measurement_noise;
  options.log = false;
  auto loop = std::make_shared<ClosedLoop>(config, std::move(blocks), options);

  diagrams::DiagramBuilder builder;
  const diagrams::Diagram* closed_loop = builder.AddSystem(loop->ReleaseDiagram());
  auto signal = [closed_loop](const std::string& name) -> const systems::OutputPort& {
    return closed_loop->GetOutputPort(name);
  };
  auto* observation = builder.AddSystem<ObservationBlock>(
      loop->model(), MakeObservationScaling(robot, config.trajectory.peak_speed_m_per_s, spec.scales));
  for (int i = 0; i < observation->num_input_ports(); ++i) {
    builder.Connect(signal(observation->get_input_port(i).get_name()), observation->get_input_port(i));
  }
  RewardScales scales;
  scales.position_error_m = spec.scales.position_error_scale_m;
  scales.velocity_error_m_per_s = spec.scales.velocity_error_scale_m_per_s;
  scales.tension_range_n = robot.tension_max_n - robot.tension_min_n;
  scales.slider_travel_m = std::max(robot.slider_max_m - robot.slider_min_m, 1e-9);
  scales.orientation_error_rad = spec.pose_error.orientation_error_rad;
  scales.angular_velocity_error_rad_per_s = spec.pose_error.angular_velocity_error_rad_per_s;
  auto* reward = builder.AddSystem<RewardBlock>(RewardOf(spec.agent), spec.weights, scales, robot.tension_min_n);
  for (int i = 0; i < reward->num_input_ports(); ++i) {
    const auto& input = reward->get_input_port(i);
    if (input.get_name() == "slider_prior") continue;
    builder.Connect(signal(input.get_name()), input);
  }
  if (spec.agent == Agent::kSlider) {
    System* prior = builder.AddSystem(std::move(spec.prior_block));
    builder.Connect(signal("desired_pose"), prior->GetInputPort("desired_pose"));
    builder.Connect(prior->get_output_port(0), reward->GetInputPort("slider_prior"));
  }

  // Action bounds: the rail travel for sliders, the tension limits for tensions (in a_t's order).
  Eigen::VectorXd low, high;
  auto append = [&low, &high](double lower, double upper) {
    const Eigen::Index n = low.size();
    low.conservativeResize(n + 4);
    high.conservativeResize(n + 4);
    low.tail(4).setConstant(lower);
    high.tail(4).setConstant(upper);
  };
  if (learns_sliders) append(robot.slider_min_m, robot.slider_max_m);
  if (learns_tensions) append(robot.tension_min_n, robot.tension_max_n);
  // The action reaches the closed loop through a hold sampled at each control instant, exactly as
  // a periodic controller block's output does: updates due at the same instant (the slider clamp)
  // still see the previous action, so a trained policy deployed as a PolicyBlock reproduces its
  // training rollouts bit for bit.
  auto* hold = builder.AddNamedSystem(
      "action_hold", std::make_unique<systems::ZeroOrderHold>(config.simulation.control_period_s, 0.5 * (low + high)));
  builder.ExportInput(hold->get_input_port(0), "action");
  if (learns_sliders && learns_tensions) {
    auto* split = builder.AddNamedSystem("action_split", std::make_unique<systems::Demultiplexer>(std::vector<int>{4, 4}));
    builder.Connect(*hold, *split);
    builder.Connect(split->get_output_port(0), closed_loop->GetInputPort("slider_command"));
    builder.Connect(split->get_output_port(1), closed_loop->GetInputPort("tension_command"));
  } else {
    builder.Connect(hold->get_output_port(0),
                    closed_loop->GetInputPort(learns_sliders ? "slider_command" : "tension_command"));
  }
  builder.ExportOutput(observation->get_output_port(0), "observation");
  builder.ExportOutput(reward->get_output_port(0), "reward");
  auto environment = builder.Build("environment_" + agent);

  const double period_s = config.simulation.control_period_s;
  const double side_m = robot.frame_side_m;
  const double max_error_m = spec.max_position_error_m;
  auto tracking = std::make_shared<EpisodeTracking>();
  learning::DiagramEnv::Hooks hooks;
  // Resolved once: the hooks run every step.
  const systems::OutputPort* pose_port = &closed_loop->GetOutputPort("pose");
  const systems::OutputPort* desired_port = &closed_loop->GetOutputPort("desired_pose");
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
    tracking->lifetime_squared_error_sum_m2 += squared_error;
    tracking->lifetime_squared_orientation_error_sum_rad2 += squared_orientation_error;
    ++tracking->lifetime_steps;
  };
  return {std::make_unique<learning::DiagramEnv>(std::move(environment), period_s, config.simulation.integrator, low, high,
                                       std::move(hooks)),
          tracking};
}

}  // namespace rcdpr::cdpr
