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
  if (const WitnessFunction* witness = WitnessOfGroup(group)) {
    throw std::logic_error("LeafSystem::DeclarePeriodicDiscreteUpdate: discrete group " + std::to_string(group) +
                           " of system '" + get_name() + "' is updated by witness '" + witness->name +
                           "' (a group is updated by witnesses or by one periodic event)");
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

void LeafSystem::CheckWitness(const std::string& name, const WitnessFunction::Calc& calc, bool has_action,
                              const char* action) const {
  const std::string caller = "LeafSystem::DeclareWitnessFunction: ";
  if (name.empty()) throw std::invalid_argument(caller + "system '" + get_name() + "' gave a witness without a name");
  for (const WitnessFunction& existing : witness_functions_) {
    if (existing.name == name) {
      throw std::logic_error(caller + "system '" + get_name() + "' already has a witness named '" + name + "'");
    }
  }
  if (!calc) {
    throw std::invalid_argument(caller + "witness '" + name + "' of system '" + get_name() + "' has no calc function");
  }
  if (!has_action) {
    throw std::invalid_argument(caller + "witness '" + name + "' of system '" + get_name() + "' has no " + action +
                                " callback");
  }
}

void LeafSystem::CheckGroupOfEvent(int group, const std::string& event, const char* caller) const {
  if (group < 0 || group >= num_discrete_state_groups()) {
    throw std::invalid_argument(std::string(caller) + ": " + event + " of system '" + get_name() +
                                "' updates discrete group " + std::to_string(group) + ", but the system has " +
                                std::to_string(num_discrete_state_groups()) + " discrete state groups");
  }
}

const WitnessFunction* LeafSystem::WitnessOfGroup(int group) const {
  for (const WitnessFunction& witness : witness_functions_) {
    if (witness.update && witness.group == group) return &witness;
  }
  return nullptr;
}

void LeafSystem::DeclareWitnessFunction(std::string name, WitnessDirection direction, WitnessFunction::Calc calc,
                                        PublishCallback publish) {
  CheckWitness(name, calc, static_cast<bool>(publish), "publish");
  witness_functions_.push_back({std::move(name), direction, std::move(calc), std::move(publish), -1, nullptr});
}

void LeafSystem::DeclareWitnessFunction(std::string name, WitnessDirection direction, WitnessFunction::Calc calc,
                                        int group, DiscreteUpdateCallback update) {
  CheckWitness(name, calc, static_cast<bool>(update), "update");
  CheckGroupOfEvent(group, "witness '" + name + "'", "LeafSystem::DeclareWitnessFunction");
  for (const PeriodicDiscreteUpdate& periodic : discrete_updates_) {
    if (periodic.group == group) {
      throw std::logic_error("LeafSystem::DeclareWitnessFunction: witness '" + name + "' of system '" + get_name() +
                             "' updates discrete group " + std::to_string(group) +
                             ", which a periodic discrete update already updates (a group is updated by witnesses "
                             "or by one periodic event)");
    }
  }
  witness_functions_.push_back({std::move(name), direction, std::move(calc), nullptr, group, std::move(update)});
}

void LeafSystem::DeclareInitializationDiscreteUpdate(int group, DiscreteUpdateCallback update) {
  const char* caller = "LeafSystem::DeclareInitializationDiscreteUpdate";
  CheckGroupOfEvent(group, "the initialization update", caller);
  if (!update) {
    throw std::invalid_argument(std::string(caller) + ": system '" + get_name() + "' gave no update callback");
  }
  for (const InitializationDiscreteUpdate& existing : initialization_updates_) {
    if (existing.group == group) {
      throw std::logic_error(std::string(caller) + ": discrete group " + std::to_string(group) + " of system '" +
                             get_name() + "' already has an initialization update");
    }
  }
  initialization_updates_.push_back({group, std::move(update)});
}

}  // namespace rcdpr::systems
