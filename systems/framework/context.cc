#include "systems/framework/context.h"

#include <stdexcept>
#include <string>

#include "systems/framework/leaf_system.h"
#include "systems/framework/split_mix64.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {
namespace {

constexpr int kTimeTicket = 0;

// Builds the message only on failure, so that the checks cost nothing on the hot path.
template <class Describe>
void CheckSize(const char* caller, const Describe& what, Eigen::Index expected, Eigen::Index got) {
  if (expected != got) {
    throw std::invalid_argument(std::string(caller) + ": " + what() + " has size " + std::to_string(expected) +
                                ", got a value of size " + std::to_string(got));
  }
}

}  // namespace

Context::Context(const System* system) : system_(system) {}

Context::~Context() = default;

std::unique_ptr<Context> Context::Clone() const {
  if (!is_root()) {
    throw std::logic_error("Context::Clone: only a root context can be cloned, called on the subcontext of " +
                           DescribeSystem() + "; clone its root");
  }
  std::unique_ptr<Context> copy = system_->CreateDefaultContext();
  copy->time_ = time_;
  copy->continuous_storage_ = continuous_storage_;
  copy->discrete_storage_ = discrete_storage_;
  copy->derivative_inputs_version_ = derivative_inputs_version_;
  copy->CopyOwnDataFrom(*this);
  return copy;
}

void Context::CopyOwnDataFrom(const Context& source) {
  parameters_ = source.parameters_;
  for (std::size_t i = 0; i < abstract_parameters_.size(); ++i) {
    abstract_parameters_[i] = source.abstract_parameters_[i]->Clone();
  }
  for (std::size_t i = 0; i < abstract_states_.size(); ++i) abstract_states_[i] = source.abstract_states_[i]->Clone();
  for (std::size_t i = 0; i < scratch_.size(); ++i) scratch_[i] = source.scratch_[i]->Clone();
  fixed_values_ = source.fixed_values_;
  for (std::size_t i = 0; i < fixed_abstract_values_.size(); ++i) {
    if (source.fixed_abstract_values_[i] != nullptr)
      fixed_abstract_values_[i] = source.fixed_abstract_values_[i]->Clone();
  }
  fixed_ = source.fixed_;
  random_seed_ = source.random_seed_;
  for (std::size_t i = 0; i < children_.size(); ++i) children_[i]->CopyOwnDataFrom(*source.children_[i]);
}

void Context::SetTime(double time_s) {
  root_->time_ = time_s;
  InvalidateTicket(kTimeTicket, true);
}

Eigen::Map<const Eigen::VectorXd> Context::get_continuous_state() const {
  return {root_->continuous_storage_.data() + continuous_offset_, continuous_size_};
}

Eigen::Map<Eigen::VectorXd> Context::get_mutable_continuous_state() {
  InvalidateContinuousState();
  return {root_->continuous_storage_.data() + continuous_offset_, continuous_size_};
}

void Context::SetContinuousState(const Eigen::Ref<const Eigen::VectorXd>& state) {
  CheckSize(
      "Context::SetContinuousState", [this] { return "the continuous state of " + DescribeSystem(); }, continuous_size_,
      state.size());
  get_mutable_continuous_state() = state;
}

void Context::SetTimeAndContinuousState(double time_s, const Eigen::Ref<const Eigen::VectorXd>& state) {
  if (!is_root()) {
    throw std::logic_error("Context::SetTimeAndContinuousState: only for a root context, called on " +
                           DescribeSystem());
  }
  CheckSize(
      "Context::SetTimeAndContinuousState", [this] { return "the continuous state of " + DescribeSystem(); },
      continuous_size_, state.size());
  time_ = time_s;
  continuous_storage_ = state;
  InvalidateTicket(kTimeTicket, false);
  InvalidateTicket(ticket_continuous_, false);
}

Eigen::Map<const Eigen::VectorXd> Context::get_discrete_state(int group) const {
  CheckGroupIndex(group, "Context::get_discrete_state");
  const GroupSlice& slice = root_->all_groups_[groups_[group]];
  return {root_->discrete_storage_.data() + slice.offset, slice.size};
}

Eigen::Map<Eigen::VectorXd> Context::get_mutable_discrete_state(int group) {
  CheckGroupIndex(group, "Context::get_mutable_discrete_state");
  InvalidateDiscreteStateOfGroup(groups_[group]);
  const GroupSlice& slice = root_->all_groups_[groups_[group]];
  return {root_->discrete_storage_.data() + slice.offset, slice.size};
}

void Context::SetDiscreteState(int group, const Eigen::Ref<const Eigen::VectorXd>& value) {
  CheckGroupIndex(group, "Context::SetDiscreteState");
  CheckSize(
      "Context::SetDiscreteState",
      [&] { return "discrete group " + std::to_string(group) + " of " + DescribeSystem(); },
      root_->all_groups_[groups_[group]].size, value.size());
  get_mutable_discrete_state(group) = value;
}

const Eigen::VectorXd& Context::get_numeric_parameter(int index) const {
  CheckParameterIndex(index, "Context::get_numeric_parameter");
  return parameters_[index];
}

Eigen::VectorXd& Context::get_mutable_numeric_parameter(int index) {
  CheckParameterIndex(index, "Context::get_mutable_numeric_parameter");
  InvalidateTicket(ticket_parameters_, true);
  return parameters_[index];
}

void Context::SetNumericParameter(int index, const Eigen::Ref<const Eigen::VectorXd>& value) {
  CheckParameterIndex(index, "Context::SetNumericParameter");
  CheckSize(
      "Context::SetNumericParameter", [&] { return "parameter " + std::to_string(index) + " of " + DescribeSystem(); },
      parameters_[index].size(), value.size());
  get_mutable_numeric_parameter(index) = value;
}

void Context::SetRandomSeed(std::uint64_t seed) {
  try {
    SeedTree(seed);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("random seed " + std::to_string(seed) + " of " + DescribeSystem() + ": " + e.what());
  }
}

void Context::SeedTree(std::uint64_t seed) {
  random_seed_ = seed;
  if (leaf_ != nullptr) {
    leaf_->SetRandomState(this);
    return;
  }
  // Subcontext i gets output i of SplitMix64(seed): well separated, whatever the seeds' spacing.
  for (std::size_t i = 0; i < children_.size(); ++i) children_[i]->SeedTree(SplitMix64::NthOutput(seed, i));
}

const Context& Context::get_subcontext(int index) const {
  if (index < 0 || index >= num_subcontexts()) {
    throw std::out_of_range("Context::get_subcontext: " + DescribeSystem() + " has " +
                            std::to_string(num_subcontexts()) + " subcontexts, asked for index " +
                            std::to_string(index));
  }
  return *children_[index];
}

Context& Context::get_mutable_subcontext(int index) {
  return const_cast<Context&>(static_cast<const Context*>(this)->get_subcontext(index));
}

std::string Context::DescribeSystem() const {
  std::string text = "system '" + system_->get_name() + "'";
  if (parent_ != nullptr) text += " in diagram '" + parent_->system_->get_name() + "'";
  return text;
}

namespace {

// The message is built only on failure, so that the lookup costs nothing on the hot path.
template <class Values>
AbstractValue& AbstractAt(const Values& values, int index, const char* caller, const char* kind,
                          const Context& context) {
  if (index < 0 || index >= static_cast<int>(values.size())) {
    throw std::out_of_range(std::string(caller) + ": " + context.DescribeSystem() + " has " +
                            std::to_string(values.size()) + " " + kind + ", asked for index " + std::to_string(index));
  }
  return *values[index];
}

}  // namespace

AbstractValue& Context::abstract_parameter(int index, const char* caller) const {
  return AbstractAt(abstract_parameters_, index, caller, "abstract parameters", *this);
}

const AbstractValue& Context::get_abstract_state_value(int index) const {
  return AbstractAt(abstract_states_, index, "Context::get_abstract_state", "abstract states", *this);
}

AbstractValue& Context::get_mutable_abstract_state_value(int index) {
  AbstractValue& value =
      AbstractAt(abstract_states_, index, "Context::get_mutable_abstract_state", "abstract states", *this);
  InvalidateTicket(ticket_abstract_state_, true);
  return value;
}

AbstractValue& Context::scratch(int index) const {
  return AbstractAt(scratch_, index, "Context::get_scratch", "scratch values", *this);
}

void Context::CheckGroupIndex(int group, const char* caller) const {
  if (group < 0 || group >= num_discrete_state_groups()) {
    throw std::out_of_range(std::string(caller) + ": " + DescribeSystem() + " has " +
                            std::to_string(num_discrete_state_groups()) + " discrete state groups, asked for group " +
                            std::to_string(group));
  }
}

void Context::CheckParameterIndex(int index, const char* caller) const {
  if (index < 0 || index >= num_numeric_parameters()) {
    throw std::out_of_range(std::string(caller) + ": " + DescribeSystem() + " has " +
                            std::to_string(num_numeric_parameters()) + " numeric parameters, asked for index " +
                            std::to_string(index));
  }
}

const Context& Context::FixedOwnerOfInput(int port) const {
  const internal::InputSource& source = input_sources_[port];
  const Context& owner = *source.fixed_owner;
  if (!owner.fixed_[source.fixed_port]) {
    std::string message = "InputPort::Eval: " + system_->get_input_port(port).Describe();
    if (&owner != this) {
      message += ", exported as " + owner.system_->get_input_port(source.fixed_port).Describe() + ",";
    }
    throw std::logic_error(message + " is neither connected nor fixed");
  }
  return owner;
}

const Eigen::VectorXd& Context::EvalInput(int port) const {
  const internal::InputSource& source = input_sources_[port];
  if (source.upstream != nullptr) return source.upstream->EvalLeafOutput(source.upstream_output);
  return FixedOwnerOfInput(port).fixed_values_[source.fixed_port];
}

const AbstractValue& Context::EvalAbstractInput(int port) const {
  const internal::InputSource& source = input_sources_[port];
  if (source.upstream != nullptr) return source.upstream->EvalLeafAbstractOutput(source.upstream_output);
  return *FixedOwnerOfInput(port).fixed_abstract_values_[source.fixed_port];
}

const Eigen::VectorXd& Context::EvalOutput(int port) const {
  if (leaf_ != nullptr) return EvalLeafOutput(port);
  const internal::OutputSource& source = output_sources_[port];
  return source.leaf->EvalLeafOutput(source.output);
}

const AbstractValue& Context::EvalAbstractOutput(int port) const {
  if (leaf_ != nullptr) return EvalLeafAbstractOutput(port);
  const internal::OutputSource& source = output_sources_[port];
  return source.leaf->EvalLeafAbstractOutput(source.output);
}

const Eigen::VectorXd& Context::EvalLeafOutput(int port) const {
  internal::CacheEntry& entry = cache_[port];
  if (!entry.valid) {
    leaf_->CalcOutput(*this, port, entry.value);
    entry.valid = true;
  }
  return entry.value;
}

const AbstractValue& Context::EvalLeafAbstractOutput(int port) const {
  internal::CacheEntry& entry = cache_[port];
  if (!entry.valid) {
    leaf_->CalcAbstractOutput(*this, port, entry.abstract_value.get());
    entry.valid = true;
  }
  return *entry.abstract_value;
}

void Context::CheckFixable(int port, const char* caller) const {
  if (fixable_[port]) return;
  // Explain at the level of the diagram that holds this system.
  const System& parent = *parent_->system_;
  const SubsystemInputSource source = parent.GetSubsystemInputSource(index_in_parent_, port);
  const std::string where =
      source.kind == SubsystemInputSource::Kind::kSubsystemOutput
          ? "it is connected to " + parent.get_subsystem(source.subsystem).get_output_port(source.port).Describe()
          : "it is exported as " + parent.get_input_port(source.port).Describe() + "; fix that port instead";
  throw std::logic_error(std::string(caller) + ": cannot fix " + system_->get_input_port(port).Describe() + ": " +
                         where);
}

void Context::FixInput(int port, const Eigen::Ref<const Eigen::VectorXd>& value) {
  CheckFixable(port, "InputPort::FixValue");
  fixed_values_[port] = value;
  fixed_[port] = true;
  InvalidateTicket(ticket_fixed_inputs_[port], true);
}

void Context::FixAbstractInput(int port, const AbstractValue& value) {
  CheckFixable(port, "InputPort::FixAbstractValue");
  fixed_abstract_values_[port]->SetFrom(value);
  fixed_[port] = true;
  InvalidateTicket(ticket_fixed_inputs_[port], true);
}

void Context::InvalidateTicket(int ticket, bool counts_as_outside_change) {
  const internal::Ticket& entry = root_->tickets_[ticket];
  for (internal::CacheEntry* dependent : entry.dependents) dependent->valid = false;
  if (counts_as_outside_change && entry.reaches_derivatives) ++root_->derivative_inputs_version_;
}

void Context::InvalidateContinuousState() { InvalidateTicket(ticket_continuous_, true); }

void Context::InvalidateDiscreteStateOfGroup(int group) {
  InvalidateTicket(root_->all_groups_[group].owner->ticket_discrete_, true);
}

}  // namespace rcdpr::systems
