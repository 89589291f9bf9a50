#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/abstract_value.h"

namespace rcdpr::systems {

class Context;
class InputPort;
class LeafSystem;
class OutputPort;
class System;

namespace internal {

class ContextTreeBuilder;

// One output value of one leaf system in one Context: `value` for a vector port, `abstract_value`
// for an abstract one.
struct CacheEntry {
  Eigen::VectorXd value;
  std::unique_ptr<AbstractValue> abstract_value;
  bool valid = false;
};

// Where an input port of a context takes its value, resolved through every diagram level: the
// output of an upstream leaf, or else the value fixed on `fixed_owner` (the context where the
// chain of exports ends).
struct InputSource {
  const Context* upstream = nullptr;
  int upstream_output = -1;
  Context* fixed_owner = nullptr;
  int fixed_port = -1;
};

// Where an output port of a diagram context takes its value: an output of a leaf context.
struct OutputSource {
  const Context* leaf = nullptr;
  int output = -1;
};

// What a change to one source of data (time, one system's state or parameters, one fixed input)
// invalidates: the cached outputs downstream of it, and whether it reaches any time derivative.
struct Ticket {
  std::vector<CacheEntry*> dependents;
  bool reaches_derivatives = false;
};

}  // namespace internal

// All run-time data of one System: time, continuous state, discrete state groups, abstract state,
// numeric and abstract parameters, scratch, fixed input values, the random seed and the output
// cache. A Context
// of a Diagram is a tree of subcontexts, one per subsystem; state is stored once, contiguously, in
// the root, and each subcontext views its slice. A System is const and shared; each simulation
// (each thread) has its own Context.
//
// Writes through this class invalidate exactly the cached outputs that depend on what changed
// (see Prerequisites). Getting mutable access counts as a change.
class Context {
 public:
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  const System& get_system() const { return *system_; }
  bool is_root() const { return parent_ == nullptr; }

  // A deep, independent copy of this root context: time, continuous, discrete and abstract state,
  // numeric and abstract parameters, scratch (random engines included, so that a branch draws the
  // numbers the original would), fixed input values and random seeds, in a context built afresh for the same
  // system. The cache is not copied: every cached output of the copy starts invalid and is
  // recomputed on demand, to the same values. Throws std::logic_error for a subcontext (its data
  // lives in its root). A Simulator can take the copy and continue from it.
  std::unique_ptr<Context> Clone() const;

  double get_time() const { return root_->time_; }
  void SetTime(double time_s);

  int num_continuous_states() const { return continuous_size_; }
  Eigen::Map<const Eigen::VectorXd> get_continuous_state() const;
  Eigen::Map<Eigen::VectorXd> get_mutable_continuous_state();
  void SetContinuousState(const Eigen::Ref<const Eigen::VectorXd>& state);
  // The integrator's path: sets time and the whole continuous state of this (root) context, and
  // invalidates what depends on them, without counting as an outside change (see
  // get_derivative_inputs_version).
  void SetTimeAndContinuousState(double time_s, const Eigen::Ref<const Eigen::VectorXd>& state);

  int num_discrete_state_groups() const { return static_cast<int>(groups_.size()); }
  Eigen::Map<const Eigen::VectorXd> get_discrete_state(int group) const;
  Eigen::Map<Eigen::VectorXd> get_mutable_discrete_state(int group);
  void SetDiscreteState(int group, const Eigen::Ref<const Eigen::VectorXd>& value);

  // Numeric parameters exist on leaf contexts.
  int num_numeric_parameters() const { return static_cast<int>(parameters_.size()); }
  const Eigen::VectorXd& get_numeric_parameter(int index) const;
  Eigen::VectorXd& get_mutable_numeric_parameter(int index);
  void SetNumericParameter(int index, const Eigen::Ref<const Eigen::VectorXd>& value);

  // Abstract parameters exist on leaf contexts: values of any C++ type (a trajectory, a map), part
  // of what Prerequisites::Parameters() covers. Mutable access counts as a change.
  int num_abstract_parameters() const { return static_cast<int>(abstract_parameters_.size()); }
  template <class T>
  const T& get_abstract_parameter(int index) const {
    return abstract_parameter(index, "Context::get_abstract_parameter").get_value<T>();
  }
  template <class T>
  T& get_mutable_abstract_parameter(int index) {
    AbstractValue& value = abstract_parameter(index, "Context::get_mutable_abstract_parameter");
    InvalidateTicket(ticket_parameters_, true);
    return value.get_mutable_value<T>();
  }

  // Abstract state exists on leaf contexts: state of any C++ type, cached like the rest of the
  // state (what declares Prerequisites::AbstractState() is recomputed after it changed) and
  // changed only through a mutable Context: by the user, or by a periodic abstract update (see
  // LeafSystem::DeclarePeriodicAbstractUpdate). Mutable access counts as a change.
  int num_abstract_states() const { return static_cast<int>(abstract_states_.size()); }
  template <class T>
  const T& get_abstract_state(int index) const {
    return get_abstract_state_value(index).get_value<T>();
  }
  template <class T>
  T& get_mutable_abstract_state(int index) {
    return get_mutable_abstract_state_value(index).get_mutable_value<T>();
  }
  const AbstractValue& get_abstract_state_value(int index) const;
  AbstractValue& get_mutable_abstract_state_value(int index);

  // Scratch exists on leaf contexts: per-context working memory of a system's callbacks (logs,
  // solver workspaces with their warm starts, random engines whose draws an update writes into
  // state). It is not state: nothing is cached on it, it is mutable through a const Context (event
  // callbacks see one), and an output or derivative must not depend on what it holds.
  int num_scratch() const { return static_cast<int>(scratch_.size()); }
  template <class T>
  const T& get_scratch(int index) const {
    return scratch(index).get_value<T>();
  }
  template <class T>
  T& get_mutable_scratch(int index) const {
    return scratch(index).get_mutable_value<T>();
  }

  // The seed from which this context's random systems draw; setting it on a diagram context
  // derives a distinct seed for every subcontext, then lets each random system re-seed. A random
  // system that cannot (std::runtime_error) fails naming this seed: its own is a derived one.
  std::uint64_t get_random_seed() const { return random_seed_; }
  void SetRandomSeed(std::uint64_t seed);

  int num_subcontexts() const { return static_cast<int>(children_.size()); }
  const Context& get_subcontext(int index) const;
  Context& get_mutable_subcontext(int index);

  // Counts the changes, other than the integrator's own writes, that reach a time derivative
  // (discrete updates that changed a value, parameters, fixed inputs, state set from outside). A
  // simulator reinitialises its integrator when this moved. Kept on the root.
  std::uint64_t get_derivative_inputs_version() const { return root_->derivative_inputs_version_; }

  // "system 'plant' (in 'loop')": the system's name with its path, for messages.
  std::string DescribeSystem() const;

 private:
  friend class InputPort;
  friend class OutputPort;
  friend class System;
  friend class internal::ContextTreeBuilder;

  explicit Context(const System* system);

  // SetRandomSeed without naming the seed in errors: the step for each context of the tree.
  void SeedTree(std::uint64_t seed);

  // Clone's step for one context of the tree: copies this context's own data (and recursively its
  // subcontexts') from `source`, a context of the same system at the same place in its tree.
  void CopyOwnDataFrom(const Context& source);

  AbstractValue& abstract_parameter(int index, const char* caller) const;
  // Scratch is mutable through a const Context (see above).
  AbstractValue& scratch(int index) const;
  void CheckGroupIndex(int group, const char* caller) const;
  void CheckParameterIndex(int index, const char* caller) const;

  const Eigen::VectorXd& EvalInput(int port) const;
  const Eigen::VectorXd& EvalOutput(int port) const;
  const Eigen::VectorXd& EvalLeafOutput(int port) const;
  const AbstractValue& EvalAbstractInput(int port) const;
  const AbstractValue& EvalAbstractOutput(int port) const;
  const AbstractValue& EvalLeafAbstractOutput(int port) const;
  // The context whose fixed value input `port` reads; throws when the port is neither connected
  // nor fixed.
  const Context& FixedOwnerOfInput(int port) const;
  void FixInput(int port, const Eigen::Ref<const Eigen::VectorXd>& value);
  void FixAbstractInput(int port, const AbstractValue& value);
  void CheckFixable(int port, const char* caller) const;

  void InvalidateTicket(int ticket, bool counts_as_outside_change);
  void InvalidateContinuousState();
  void InvalidateDiscreteStateOfGroup(int group);

  // Structure (set by ContextTreeBuilder).
  const System* system_;
  const LeafSystem* leaf_ = nullptr;  // null for diagram contexts
  Context* parent_ = nullptr;
  int index_in_parent_ = -1;
  Context* root_ = this;
  std::vector<std::unique_ptr<Context>> children_;

  // Data owned by the root and viewed by every context.
  double time_ = 0.0;
  Eigen::VectorXd continuous_storage_;
  Eigen::VectorXd discrete_storage_;
  struct GroupSlice {
    int offset;
    int size;
    Context* owner;  // the leaf context that declared the group
  };
  std::vector<GroupSlice> all_groups_;
  std::vector<internal::Ticket> tickets_;
  std::uint64_t derivative_inputs_version_ = 0;

  // This context's view.
  int continuous_offset_ = 0;
  int continuous_size_ = 0;
  std::vector<int> groups_;                             // indices into root_->all_groups_
  std::vector<Context*> leaves_with_continuous_state_;  // in this subtree, in state order

  // Leaf data.
  std::vector<Eigen::VectorXd> parameters_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameters_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_states_;
  std::vector<std::unique_ptr<AbstractValue>> scratch_;
  mutable std::vector<internal::CacheEntry> cache_;

  // Inputs and outputs, resolved through the diagram tree.
  std::vector<internal::InputSource> input_sources_;
  std::vector<internal::OutputSource> output_sources_;  // diagram contexts only
  std::vector<Eigen::VectorXd> fixed_values_;
  std::vector<std::unique_ptr<AbstractValue>> fixed_abstract_values_;  // null for vector ports
  std::vector<char> fixed_;
  std::vector<char> fixable_;

  // Tickets of this context (indices into root_->tickets_).
  int ticket_continuous_ = -1;
  int ticket_discrete_ = -1;
  int ticket_parameters_ = -1;
  int ticket_abstract_state_ = -1;
  std::vector<int> ticket_fixed_inputs_;

  std::uint64_t random_seed_ = 0;
};

}  // namespace rcdpr::systems
