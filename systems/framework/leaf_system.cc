#include "systems/framework/leaf_system.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::systems {

LeafSystem::LeafSystem(std::string name) : System(std::move(name)) {}

bool LeafSystem::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  return output_prerequisites(output).DependsOnInput(input);
}

const Eigen::VectorXd& LeafSystem::default_discrete_state(int group) const {
  if (group < 0 || group >= num_discrete_state_groups()) {
    throw std::out_of_range("LeafSystem::default_discrete_state: system '" + get_name() + "' has " +
                            std::to_string(num_discrete_state_groups()) + " discrete state groups, asked for group " +
                            std::to_string(group));
  }
  return default_discrete_states_[group];
}

const Eigen::VectorXd& LeafSystem::default_numeric_parameter(int index) const {
  if (index < 0 || index >= num_numeric_parameters()) {
    throw std::out_of_range("LeafSystem::default_numeric_parameter: system '" + get_name() + "' has " +
                            std::to_string(num_numeric_parameters()) + " numeric parameters, asked for index " +
                            std::to_string(index));
  }
  return default_parameters_[index];
}

const AbstractValue& LeafSystem::abstract_state_model(int index) const {
  if (index < 0 || index >= num_abstract_states()) {
    throw std::out_of_range("LeafSystem::abstract_state_model: system '" + get_name() + "' has " +
                            std::to_string(num_abstract_states()) + " abstract states, asked for index " +
                            std::to_string(index));
  }
  return *abstract_models_[index];
}

const Prerequisites& LeafSystem::output_prerequisites(int output) const {
  get_output_port(output);
  return output_prerequisites_[output];
}

void LeafSystem::CalcOutput(const Context& context, int output, Eigen::Ref<Eigen::VectorXd> value) const {
  output_calcs_[output](context, value);
}

void LeafSystem::DoCalcTimeDerivatives(const Context& /*context*/, Eigen::Ref<Eigen::VectorXd> /*derivatives*/) const {
  throw std::logic_error("LeafSystem::DoCalcTimeDerivatives: system '" + get_name() + "' declares " +
                         std::to_string(num_continuous_states()) +
                         " continuous states but does not override DoCalcTimeDerivatives");
}

void LeafSystem::SetRandomState(Context* /*context*/) const {}

const InputPort& LeafSystem::DeclareVectorInputPort(std::string name, int size) {
  return AddInputPort(std::move(name), size);
}

const OutputPort& LeafSystem::DeclareVectorOutputPort(std::string name, int size, OutputCalc calc,
                                                      Prerequisites prerequisites) {
  if (!calc) {
    throw std::invalid_argument("LeafSystem::DeclareVectorOutputPort: output port '" + name + "' of system '" +
                                get_name() + "' has no calc function");
  }
  const OutputPort& port = AddOutputPort(std::move(name), size);
  output_calcs_.push_back(std::move(calc));
  output_prerequisites_.push_back(std::move(prerequisites));
  return port;
}

void LeafSystem::DeclareContinuousState(int size) {
  if (size < 0) {
    throw std::invalid_argument("LeafSystem::DeclareContinuousState: system '" + get_name() +
                                "' needs a size >= 0, got " + std::to_string(size));
  }
  DeclareContinuousState(Eigen::VectorXd::Zero(size));
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& initial_state) {
  if (default_continuous_state_.size() != 0) {
    throw std::logic_error("LeafSystem::DeclareContinuousState: system '" + get_name() +
                           "' already declared its continuous state");
  }
  default_continuous_state_ = initial_state;
}

int LeafSystem::DeclareDiscreteState(int size) {
  if (size <= 0) {
    throw std::invalid_argument("LeafSystem::DeclareDiscreteState: system '" + get_name() +
                                "' needs a group size > 0, got " + std::to_string(size));
  }
  return DeclareDiscreteState(Eigen::VectorXd::Zero(size));
}

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& initial_state) {
  default_discrete_states_.push_back(initial_state);
  return num_discrete_state_groups() - 1;
}

int LeafSystem::DeclareNumericParameter(const Eigen::VectorXd& default_value) {
  default_parameters_.push_back(default_value);
  return num_numeric_parameters() - 1;
}

int LeafSystem::DeclareAbstractStateValue(std::unique_ptr<AbstractValue> model) {
  abstract_models_.push_back(std::move(model));
  return num_abstract_states() - 1;
}

void LeafSystem::CheckPeriod(double period_s, double offset_s, const char* caller) const {
  if (!(std::isfinite(period_s) && period_s > 0.0) || !(std::isfinite(offset_s) && offset_s >= 0.0)) {
    throw std::invalid_argument(std::string(caller) + ": system '" + get_name() +
                                "' needs a finite period > 0 and offset >= 0, got period " + std::to_string(period_s) +
                                " s and offset " + std::to_string(offset_s) + " s");
  }
}

void LeafSystem::DeclarePeriodicDiscreteUpdate(double period_s, double offset_s, int group,
                                               DiscreteUpdateCallback update) {
  CheckPeriod(period_s, offset_s, "LeafSystem::DeclarePeriodicDiscreteUpdate");
  default_discrete_state(group);
  for (const auto& existing : discrete_updates_) {
    if (existing.group == group) {
      throw std::logic_error("LeafSystem::DeclarePeriodicDiscreteUpdate: discrete group " + std::to_string(group) +
                             " of system '" + get_name() + "' already has an update event");
    }
  }
  if (!update) {
    throw std::invalid_argument("LeafSystem::DeclarePeriodicDiscreteUpdate: system '" + get_name() +
                                "' gave no update callback");
  }
  discrete_updates_.push_back({period_s, offset_s, group, std::move(update)});
}

void LeafSystem::DeclarePeriodicPublish(double period_s, double offset_s, PublishCallback publish) {
  CheckPeriod(period_s, offset_s, "LeafSystem::DeclarePeriodicPublish");
  if (!publish) {
    throw std::invalid_argument("LeafSystem::DeclarePeriodicPublish: system '" + get_name() +
                                "' gave no publish callback");
  }
  periodic_publishes_.push_back({period_s, offset_s, std::move(publish)});
}

void LeafSystem::DeclarePerStepPublish(PublishCallback publish) {
  if (!publish) {
    throw std::invalid_argument("LeafSystem::DeclarePerStepPublish: system '" + get_name() +
                                "' gave no publish callback");
  }
  per_step_publishes_.push_back(std::move(publish));
}

}  // namespace rcdpr::systems
