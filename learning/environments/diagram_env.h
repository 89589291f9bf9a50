#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "diagrams/diagram.h"
#include "learning/environments/environment.h"
#include "systems/analysis/simulator.h"

namespace rcdpr::learning {

// A Diagram as a Markov decision process: the diagram has an input port "action" and output ports
// "observation" and "reward". Reset(seed) restores the default context, lets `hooks.reset` set up
// the episode (seeds, initial state) and reads the first observation; Step(action) clips the action
// into its bounds, holds it on "action" for one period (a zero-order hold), simulates, and reads
// observation and reward at the end of the period. The episode is truncated when `hooks.truncated`
// says so (the reference ended) and terminated when `hooks.terminated` does (e.g. the platform left
// the workspace). This is how every rCDPR agent is trained: the closed-loop diagram with the learned
// block's slot left open as the action input.
//
// When the reward is read: after the step, at the end of the period, with this step's action still
// on "action". A reward block that reads the plant therefore scores the state the action led to,
// r(s_{t+1}, a_t), as eqs. (8)-(11) do. A cost of what happened during the step (the tensions'
// change within it, say) must be accumulated in the reward block's own state by its periodic update,
// not recomputed from the state at the end.
//
// The hooks receive the environment's diagram, so that they reach its subsystems after it was handed
// over (diagram.GetSubsystemByName("plant") and diagram.GetSubsystemContext(plant, root)).
class DiagramEnv final : public Environment {
 public:
  struct Hooks {
    using Diagram = diagrams::Diagram;
    std::function<void(const Diagram& diagram, systems::Context* root, std::uint64_t seed)> reset;
    std::function<bool(const Diagram& diagram, const systems::Context& root)> terminated;
    std::function<bool(const Diagram& diagram, const systems::Context& root, int steps)> truncated;
    // Optional: added to the reward of a step that terminates the episode (a failure's cost).
    std::function<double(const Diagram& diagram, const systems::Context& root, int steps)> termination_reward;
    // Optional: sees the context after every step (statistics, logging).
    std::function<void(const Diagram& diagram, const systems::Context& root)> after_step;
  };

  // Throws std::invalid_argument naming the port when "action", "observation" or "reward" is
  // missing or has the wrong size, or a hook is missing.
  DiagramEnv(std::unique_ptr<diagrams::Diagram> diagram, double step_period_s,
             const systems::IntegratorConfig& integrator, const Eigen::VectorXd& action_low,
             const Eigen::VectorXd& action_high, Hooks hooks);

  const diagrams::Diagram& diagram() const { return *diagram_; }
  // Holds `value` on the diagram's input port `port` (not "action") from the next step on, across
  // resets, e.g. a switch that an imitation learner sets per step. Throws std::invalid_argument
  // naming the port when there is none of that name and size.
  void FixInput(const std::string& port, const Eigen::VectorXd& value);
  const systems::Context& context() const { return simulator_->get_context(); }
  double step_period_s() const { return step_period_s_; }

 private:
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override;
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) override;

  std::unique_ptr<diagrams::Diagram> diagram_;
  std::unique_ptr<systems::Simulator> simulator_;
  double step_period_s_;
  Hooks hooks_;
  const systems::InputPort* action_port_;
  const systems::OutputPort* observation_port_;
  const systems::OutputPort* reward_port_;
  Eigen::VectorXd clipped_action_;
  int steps_ = 0;
};

}  // namespace rcdpr::learning
