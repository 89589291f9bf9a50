#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"
#include "systems/framework/periodic_event.h"
#include "systems/framework/prerequisites.h"
#include "systems/framework/system.h"
#include "systems/framework/witness_function.h"

namespace rcdpr::systems {

// The base class of every block users write. In its constructor a subclass declares its ports
// (vector or abstract), state (continuous, discrete, abstract), parameters (numeric, abstract),
// scratch and events (the Declare* methods, usable only there); it implements the computations as
// const callbacks that read a Context. Outputs are cached per Context and recomputed only when one
// of their declared Prerequisites changed.
class LeafSystem : public System {
 public:
  using OutputCalc = std::function<void(const Context&, Eigen::Ref<Eigen::VectorXd>)>;
  // Computes an abstract output into the value cached for it (of the port's type).
  using AbstractOutputCalc = std::function<void(const Context&, AbstractValue*)>;

  int num_continuous_states() const final { return static_cast<int>(default_continuous_state_.size()); }
  int num_discrete_state_groups() const final { return static_cast<int>(default_discrete_states_.size()); }
  int num_numeric_parameters() const { return static_cast<int>(default_parameters_.size()); }
  int num_abstract_parameters() const { return static_cast<int>(abstract_parameter_models_.size()); }
  int num_abstract_states() const { return static_cast<int>(abstract_state_models_.size()); }
  int num_scratch() const { return static_cast<int>(scratch_models_.size()); }

  bool HasDirectFeedthrough(int input, int output) const final;

  // Declarations, as read by contexts and simulators.
  const Eigen::VectorXd& default_continuous_state() const { return default_continuous_state_; }
  const Eigen::VectorXd& default_discrete_state(int group) const;
  const Eigen::VectorXd& default_numeric_parameter(int index) const;
  const AbstractValue& abstract_parameter_model(int index) const;
  const AbstractValue& abstract_state_model(int index) const;
  const AbstractValue& scratch_model(int index) const;
  const Prerequisites& output_prerequisites(int output) const;
  const std::vector<PeriodicDiscreteUpdate>& periodic_discrete_updates() const { return discrete_updates_; }
  const std::vector<PeriodicAbstractUpdate>& periodic_abstract_updates() const { return abstract_updates_; }
  const std::vector<PeriodicPublish>& periodic_publishes() const { return periodic_publishes_; }
  const std::vector<PublishCallback>& per_step_publishes() const { return per_step_publishes_; }

  // Computes vector output `output` into `value` (sized already). Called by the Context's cache.
  void CalcOutput(const Context& context, int output, Eigen::Ref<Eigen::VectorXd> value) const;
  // Computes abstract output `output` into `value` (of the port's type).
  void CalcAbstractOutput(const Context& context, int output, AbstractValue* value) const;
  // The hook behind CalcTimeDerivatives; the default throws (for systems with continuous state
  // that forgot to implement it).
  virtual void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const;
  // Re-seeds this system's random engines from context->get_random_seed() and redraws any random
  // state. Called by Context::SetRandomSeed and SetDefaultContext; the default does nothing.
  virtual void SetRandomState(Context* context) const;

 protected:
  explicit LeafSystem(std::string name);

  const InputPort& DeclareVectorInputPort(std::string name, int size);
  const OutputPort& DeclareVectorOutputPort(std::string name, int size, OutputCalc calc,
                                            Prerequisites prerequisites = Prerequisites::Everything());
  template <class S>
  const OutputPort& DeclareVectorOutputPort(std::string name, int size,
                                            void (S::*calc)(const Context&, Eigen::Ref<Eigen::VectorXd>) const,
                                            Prerequisites prerequisites = Prerequisites::Everything()) {
    const S* self = static_cast<const S*>(this);
    return DeclareVectorOutputPort(
        std::move(name), size,
        [self, calc](const Context& context, Eigen::Ref<Eigen::VectorXd> value) { (self->*calc)(context, value); },
        std::move(prerequisites));
  }

  // An input port carrying values of type T; `model` is the value a fixed input starts from.
  template <class T>
  const InputPort& DeclareAbstractInputPort(const std::string& name, T model) {
    return AddAbstractInputPort(name, std::make_shared<const Value<T>>(std::move(model)));
  }
  // An output port carrying values of type T: each Context caches one, starting as a copy of
  // `model`, which `calc` overwrites (so a T that holds storage keeps it between evaluations).
  template <class T>
  const OutputPort& DeclareAbstractOutputPort(const std::string& name, T model,
                                              std::function<void(const Context&, T*)> calc,
                                              const Prerequisites& prerequisites = Prerequisites::Everything()) {
    if (!calc) ThrowNoCalc(name);
    return DeclareAbstractOutputPortValue(
        name, std::make_shared<const Value<T>>(std::move(model)),
        [calc = std::move(calc)](const Context& context, AbstractValue* value) {
          calc(context, &value->get_mutable_value<T>());
        },
        prerequisites);
  }

  void DeclareContinuousState(int size);
  void DeclareContinuousState(const Eigen::VectorXd& initial_state);
  // Returns the index of the new group.
  int DeclareDiscreteState(int size);
  int DeclareDiscreteState(const Eigen::VectorXd& initial_state);
  // Returns the index of the new parameter.
  int DeclareNumericParameter(const Eigen::VectorXd& default_value);
  // Returns the index of the new abstract parameter; each Context starts with a copy of `model`.
  template <class T>
  int DeclareAbstractParameter(T model) {
    abstract_parameter_models_.push_back(std::make_unique<Value<T>>(std::move(model)));
    return num_abstract_parameters() - 1;
  }
  // Returns the index of the new abstract state (see Context::get_abstract_state); each Context
  // starts with a copy of `model`.
  template <class T>
  int DeclareAbstractState(T model) {
    abstract_state_models_.push_back(std::make_unique<Value<T>>(std::move(model)));
    return num_abstract_states() - 1;
  }
  // Returns the index of the new scratch value (see Context::get_scratch); each Context starts
  // with a copy of `model`.
  template <class T>
  int DeclareScratch(T model) {
    scratch_models_.push_back(std::make_unique<Value<T>>(std::move(model)));
    return num_scratch() - 1;
  }

  // Updates discrete group `group` at offset_s + k * period_s (k = 0, 1, ...). Each group is
  // updated by one event at most.
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s, int group, DiscreteUpdateCallback update);
  template <class S>
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s, int group,
                                     void (S::*update)(const Context&, Eigen::Ref<Eigen::VectorXd>) const) {
    const S* self = static_cast<const S*>(this);
    DeclarePeriodicDiscreteUpdate(
        period_s, offset_s, group,
        [self, update](const Context& context, Eigen::Ref<Eigen::VectorXd> next) { (self->*update)(context, next); });
  }
  // Updates abstract state `index` (of type T) at offset_s + k * period_s, with the discrete
  // updates' simultaneous semantics. The new value is written (and what depends on it
  // invalidated) only when it differs from the old one by T's operator== (always, for a T without
  // one). Each abstract state is updated by one event at most.
  void DeclarePeriodicAbstractUpdate(double period_s, double offset_s, int index, AbstractUpdateCallback update);
  template <class T>
  void DeclarePeriodicAbstractUpdate(double period_s, double offset_s, int index,
                                     std::function<void(const Context&, T*)> update) {
    if (!update) ThrowNoUpdate("LeafSystem::DeclarePeriodicAbstractUpdate");
    DeclarePeriodicAbstractUpdate(period_s, offset_s, index,
                                  [update = std::move(update)](const Context& context, AbstractValue* next) {
                                    update(context, &next->get_mutable_value<T>());
                                  });
  }
  void DeclarePeriodicPublish(double period_s, double offset_s, PublishCallback publish);
  // Publishes at the end of every simulator step (and once at Simulator::Initialize).
  void DeclarePerStepPublish(PublishCallback publish);

 private:
  const OutputPort& DeclareAbstractOutputPortValue(std::string name, std::shared_ptr<const AbstractValue> model,
                                                   AbstractOutputCalc calc, Prerequisites prerequisites);
  void CheckPeriod(double period_s, double offset_s, const char* caller) const;
  [[noreturn]] void ThrowNoCalc(const std::string& port_name) const;
  [[noreturn]] void ThrowNoUpdate(const char* caller) const;

  Eigen::VectorXd default_continuous_state_;
  std::vector<Eigen::VectorXd> default_discrete_states_;
  std::vector<Eigen::VectorXd> default_parameters_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameter_models_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_state_models_;
  std::vector<std::unique_ptr<AbstractValue>> scratch_models_;
  std::vector<OutputCalc> output_calcs_;                   // empty for abstract ports
  std::vector<AbstractOutputCalc> abstract_output_calcs_;  // empty for vector ports
  std::vector<Prerequisites> output_prerequisites_;
  std::vector<PeriodicDiscreteUpdate> discrete_updates_;
  std::vector<PeriodicAbstractUpdate> abstract_updates_;
  std::vector<PeriodicPublish> periodic_publishes_;
  std::vector<PublishCallback> per_step_publishes_;

  // Zero-crossing events (witness functions) and initialization updates; see witness_function.h
  // and the Simulator for when they run.
 public:
  const std::vector<WitnessFunction>& witness_functions() const { return witness_functions_; }
  const std::vector<InitializationDiscreteUpdate>& initialization_discrete_updates() const {
    return initialization_updates_;
  }

 protected:
  // A witness whose crossing publishes.
  void DeclareWitnessFunction(std::string name, WitnessDirection direction, WitnessFunction::Calc calc,
                              PublishCallback publish);
  // A witness whose crossing updates discrete group `group`. A group is updated either by
  // witnesses or by one periodic event, not both; when several witnesses of one group trigger at
  // once, their callbacks run in declaration order on one `next`, each reading the pre-update context.
  void DeclareWitnessFunction(std::string name, WitnessDirection direction, WitnessFunction::Calc calc, int group,
                              DiscreteUpdateCallback update);
  // Updates `group` once in Simulator::Initialize, before its publishes (one per group).
  void DeclareInitializationDiscreteUpdate(int group, DiscreteUpdateCallback update);

 private:
  void CheckWitness(const std::string& name, const WitnessFunction::Calc& calc, bool has_action,
                    const char* action) const;
  void CheckGroupOfEvent(int group, const std::string& event, const char* caller) const;
  // The first witness that updates `group`, or null.
  const WitnessFunction* WitnessOfGroup(int group) const;

  std::vector<WitnessFunction> witness_functions_;
  std::vector<InitializationDiscreteUpdate> initialization_updates_;
};

}  // namespace rcdpr::systems
