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

namespace {

const AbstractValue& ModelAt(const std::vector<std::unique_ptr<AbstractValue>>& models, int index, const char* caller,
                             const char* kind, const std::string& system) {
  if (index < 0 || index >= static_cast<int>(models.size())) {
    throw std::out_of_range(std::string(caller) + ": system '" + system + "' has " + std::to_string(models.size()) +
                            " " + kind + ", asked for index " + std::to_string(index));
  }
  return *models[index];
}

}  // namespace

const AbstractValue& LeafSystem::abstract_parameter_model(int index) const {
  return ModelAt(abstract_parameter_models_, index, "LeafSystem::abstract_parameter_model", "abstract parameters",
                 get_name());
}

const AbstractValue& LeafSystem::abstract_state_model(int index) const {
  return ModelAt(abstract_state_models_, index, "LeafSystem::abstract_state_model", "abstract states", get_name());
}

const AbstractValue& LeafSystem::scratch_model(int index) const {
  return ModelAt(scratch_models_, index, "LeafSystem::scratch_model", "scratch values", get_name());
}

const Prerequisites& LeafSystem::output_prerequisites(int output) const {
  get_output_port(output);
  return output_prerequisites_[output];
}

void LeafSystem::CalcOutput(const Context& context, int output, Eigen::Ref<Eigen::VectorXd> value) const {
  output_calcs_[output](context, value);
}

void LeafSystem::CalcAbstractOutput(const Context& context, int output, AbstractValue* value) const {
  abstract_output_calcs_[output](context, value);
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
  if (!calc) ThrowNoCalc(name);
  const OutputPort& port = AddOutputPort(std::move(name), size);
  output_calcs_.push_back(std::move(calc));
  abstract_output_calcs_.emplace_back();
  output_prerequisites_.push_back(std::move(prerequisites));
  return port;
}

const OutputPort& LeafSystem::DeclareAbstractOutputPortValue(std::string name,
                                                             std::shared_ptr<const AbstractValue> model,
                                                             AbstractOutputCalc calc, Prerequisites prerequisites) {
  const OutputPort& port = AddAbstractOutputPort(std::move(name), std::move(model));
  output_calcs_.emplace_back();
  abstract_output_calcs_.push_back(std::move(calc));
  output_prerequisites_.push_back(std::move(prerequisites));
  return port;
}

void LeafSystem::ThrowNoCalc(const std::string& port_name) const {
  throw std::invalid_argument("LeafSystem::Declare*OutputPort: output port '" + port_name + "' of system '" +
                              get_name() + "' has no calc function");
}

void LeafSystem::ThrowNoUpdate(const char* caller) const {
  throw std::invalid_argument(std::string(caller) + ": system '" + get_name() + "' gave no update callback");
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
  if (!update) ThrowNoUpdate("LeafSystem::DeclarePeriodicDiscreteUpdate");
  discrete_updates_.push_back({period_s, offset_s, group, std::move(update)});
}

void LeafSystem::DeclarePeriodicAbstractUpdate(double period_s, double offset_s, int index,
                                               AbstractUpdateCallback update) {
  CheckPeriod(period_s, offset_s, "LeafSystem::DeclarePeriodicAbstractUpdate");
  abstract_state_model(index);
  for (const auto& existing : abstract_updates_) {
    if (existing.index == index) {
      throw std::logic_error("LeafSystem::DeclarePeriodicAbstractUpdate: abstract state " + std::to_string(index) +
                             " of system '" + get_name() + "' already has an update event");
    }
  }
  if (!update) ThrowNoUpdate("LeafSystem::DeclarePeriodicAbstractUpdate");
  abstract_updates_.push_back({period_s, offset_s, index, std::move(update)});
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
