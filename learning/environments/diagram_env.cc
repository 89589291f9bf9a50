#include "learning/environments/diagram_env.h"

#include <stdexcept>
#include <string>

namespace rcdpr::learning {
namespace {

int ObservationSizeOf(const diagrams::Diagram& diagram) { return diagram.GetOutputPort("observation").size(); }

}  // namespace

DiagramEnv::DiagramEnv(std::unique_ptr<diagrams::Diagram> diagram, double step_period_s,
                       const systems::IntegratorConfig& integrator, const Eigen::VectorXd& action_low,
                       const Eigen::VectorXd& action_high, Hooks hooks)
    : Environment(ObservationSizeOf(*diagram), action_low, action_high),
      diagram_(std::move(diagram)),
      step_period_s_(step_period_s),
      hooks_(std::move(hooks)),
      action_port_(&diagram_->GetInputPort("action")),
      observation_port_(&diagram_->GetOutputPort("observation")),
      reward_port_(&diagram_->GetOutputPort("reward")) {
  if (action_port_->size() != action_low.size()) {
    throw std::invalid_argument("DiagramEnv: input port 'action' of diagram '" + diagram_->get_name() + "' has size " +
                                std::to_string(action_port_->size()) + ", the action bounds have " +
                                std::to_string(action_low.size()));
  }
  if (reward_port_->size() != 1) {
    throw std::invalid_argument("DiagramEnv: output port 'reward' of diagram '" + diagram_->get_name() +
                                "' must have size 1, has " + std::to_string(reward_port_->size()));
  }
  if (!hooks_.reset || !hooks_.terminated || !hooks_.truncated) {
    throw std::invalid_argument("DiagramEnv: the reset, terminated and truncated hooks are all needed");
  }
  if (!(step_period_s > 0.0)) throw std::invalid_argument("DiagramEnv: the step period must be > 0 s");
  simulator_ = std::make_unique<systems::Simulator>(*diagram_, nullptr, integrator);
  clipped_action_ = action_low;
}

void DiagramEnv::FixInput(const std::string& port, const Eigen::VectorXd& value) {
  const systems::InputPort& input = diagram_->GetInputPort(port);
  if (&input == action_port_) throw std::invalid_argument("DiagramEnv::FixInput: 'action' is set by Step");
  if (input.size() != value.size()) {
    throw std::invalid_argument("DiagramEnv::FixInput: input port '" + port + "' has size " +
                                std::to_string(input.size()) + ", the value " + std::to_string(value.size()));
  }
  input.FixValue(&simulator_->get_mutable_context(), value);
}

void DiagramEnv::DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) {
  systems::Context& context = simulator_->get_mutable_context();
  diagram_->SetDefaultContext(&context);
  // Hold the middle of the action box until the first step sets an action.
  action_port_->FixValue(&context, 0.5 * (action_low() + action_high()));
  hooks_.reset(*diagram_, &context, seed);
  simulator_->Initialize();
  steps_ = 0;
  observation = observation_port_->Eval(context);
}

void DiagramEnv::DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) {
  systems::Context& context = simulator_->get_mutable_context();
  clipped_action_ = action.cwiseMax(action_low()).cwiseMin(action_high());
  action_port_->FixValue(&context, clipped_action_);
  ++steps_;
  simulator_->AdvanceTo(steps_ * step_period_s_);
  result->observation = observation_port_->Eval(context);
  result->reward = reward_port_->Eval(context)[0];
  result->terminated = hooks_.terminated(*diagram_, context);
  if (result->terminated && hooks_.termination_reward) {
    result->reward += hooks_.termination_reward(*diagram_, context, steps_);
  }
  result->truncated = !result->terminated && hooks_.truncated(*diagram_, context, steps_);
  if (hooks_.after_step) hooks_.after_step(*diagram_, context);
}

}  // namespace rcdpr::learning
