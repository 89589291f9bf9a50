#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "systems/analysis/integrator.h"
#include "systems/analysis/integrator_config.h"
#include "systems/framework/context.h"
#include "systems/framework/leaf_system.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

struct SimulatorStatistics {
  long steps = 0;             // simulator steps: intervals between event times
  long integrator_steps = 0;  // internal steps of the integrator
  long derivative_evaluations = 0;
  long discrete_updates = 0;   // discrete update callbacks run
  long publishes = 0;          // publish callbacks run (periodic, witness and per-step)
  long integrator_resets = 0;  // integrator (re)initialisations
  long witness_events = 0;     // witness crossings that triggered an action
};

// Advances a System in time. Between event times it integrates the continuous state (CVODE BDF or
// Adams, or fixed-step RK4); at each event time it runs the periodic discrete and abstract updates
// due then. Witness functions (zero-crossing events, witness_function.h) end a step where they
// trigger.
//
// Timing. Event k of a periodic event fires at offset + k * period, computed from the integer k (so
// times never drift) and rounded to a whole nanosecond (so one instant is one double, whichever
// events land on it); two times are the same instant when they agree within 1e-12 (relative,
// absolute below 1 s). AdvanceTo(t) handles events in [now, t) and ends with the state at t, or at
// the event time that is t's instant, before the updates due then (as Drake does): a 1 ms update
// fires exactly 10,000 times in AdvanceTo(10), and advancing in pieces integrates exactly the same
// intervals as advancing at once.
//
// Witnesses. The integrator watches every witness of the diagram and ends its step just after the
// first crossing: CVODE's root finding, or bisection for RK4 and for a system without continuous
// state (to IntegratorConfig::witness_time_tolerance_s), in each case at the bracket's right end,
// where the witness has its new sign. A crossing is thus a step end like an event time: the
// triggered witnesses' publishes run with that step's publishes, and their discrete updates run at
// the start of the next step, together with the periodic updates due then. When AdvanceTo ends at
// a crossing (or the crossing is its end time's instant), those updates wait for the next
// AdvanceTo, as periodic updates at the end time do; Initialize drops them (they are not part of
// the Context, so a Context::Clone does not carry them either). Initialize runs the initialization
// updates (LeafSystem::DeclareInitializationDiscreteUpdate) first, whether it publishes or not, so
// that a block can set its state from the start time.
//
// Order at one instant. All discrete and abstract updates due at the same time read the state from
// before any of them (simultaneous semantics), then their results are written together, each only
// if it changed the value; so the result does not depend on an order. Updates are computed in subsystem order; witness
// updates of one group that trigger together run in declaration order on one value. Publish events see the state at the
// end of a step: periodic publishes due then, then the triggered witnesses' publishes, then per-step publishes, then
// the monitor.
//
// The integrator is reset only when something its derivatives see changed other than through
// integration (Context::get_derivative_inputs_version): a discrete update that changed a value,
// a parameter, a fixed input, or state set by the user. Steady-state AdvanceTo allocates nothing.
class Simulator {
 public:
  using Monitor = std::function<void(const Context&)>;
  // The CPU time one system's discrete updates took (thread CPU time: waiting for a lock, another
  // thread or the operating system does not count).
  struct UpdateTiming {
    const System* system;
    long calls = 0;
    double cpu_time_s = 0.0;
  };

  // Simulates `system` (which must outlive the simulator) in `context` (a root context of it),
  // or in a new default context when null.
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr,
                     const IntegratorConfig& config = {});

  // Replaces the integrator; takes effect at the next Initialize.
  void set_integrator_config(const IntegratorConfig& config);
  const IntegratorConfig& get_integrator_config() const { return config_; }
  // Called after Initialize and after every step.
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

  // Prepares events from the context's current time and state, runs the initialization updates
  // and resets the integrator; publishes once. Call again after changing the context by hand to
  // start a new run.
  void Initialize();
  void AdvanceTo(double end_time_s);
  // Whether Initialize publishes (on by default). Off for a simulator continuing from a Context
  // that an earlier run already published at its current time (a Context::Clone taken after
  // AdvanceTo): the publishes due now are skipped, so the branch's logs do not repeat that instant.
  // Takes effect at the next Initialize.
  void set_publish_at_initialization(bool publish) { publish_at_initialization_ = publish; }

  const Context& get_context() const { return *context_; }
  Context& get_mutable_context() { return *context_; }
  const SimulatorStatistics& get_statistics() const { return statistics_; }
  void ResetStatistics();
  // Measures the CPU time of every periodic and witness discrete update callback (two clock reads
  // per update; off by default). Takes effect at the next Initialize.
  void set_measure_update_time(bool measure) { measure_update_time_ = measure; }
  // Per leaf system with discrete updates, accumulated since Initialize (empty unless measured).
  std::vector<UpdateTiming> GetUpdateTimings() const;

 private:
  // A periodic update of a discrete group (`discrete`) or of an abstract state (`abstract`).
  struct TimedUpdate {
    Context* leaf;
    double period_s;
    double offset_s;
    const PeriodicDiscreteUpdate* discrete;
    const PeriodicAbstractUpdate* abstract;
    long next_index;
    Eigen::VectorXd next_value;                    // the value a discrete update computes
    std::unique_ptr<AbstractValue> next_abstract;  // the value an abstract update computes
    long calls = 0;
    double cpu_time_s = 0.0;
  };
  struct TimedPublish {
    const Context* leaf;
    const PeriodicPublish* event;
    long next_index;
  };
  struct StepPublish {
    const Context* leaf;
    const PublishCallback* publish;
  };
  struct WitnessEvent {
    ContextWitness witness;
    Eigen::VectorXd next_value;  // scratch of a discrete update
    long calls = 0;
    double cpu_time_s = 0.0;
  };
  struct InitializationUpdate {
    Context* leaf;
    const InitializationDiscreteUpdate* event;
    Eigen::VectorXd next_value;
  };

  void CollectEvents(Context* context);
  void ApplyInitializationUpdates();
  void ApplyDueDiscreteUpdates(double time_s);
  static void ComputeUpdate(TimedUpdate* update);
  static void WriteUpdate(TimedUpdate* update);
  // Runs the update of pending witness `index` into its scratch value.
  void CalcWitnessUpdate(int index);
  // `triggered`: the witnesses (indices into witnesses_) whose crossing ended the step, or null.
  void DispatchPublishes(double time_s, const std::vector<int>* triggered);
  // The time-only counterpart of the integrator for a system without continuous state: moves the
  // time to `end_time_s`, or to the first witness crossing before it.
  double AdvanceTimeOnly(double end_time_s, const std::vector<int>** triggered);
  double NextEventTime(double end_time_s) const;

  const System& system_;
  std::unique_ptr<Context> context_;
  IntegratorConfig config_;
  std::unique_ptr<Integrator> integrator_;
  Monitor monitor_;
  std::vector<TimedUpdate> updates_;
  std::vector<TimedPublish> publishes_;
  std::vector<StepPublish> step_publishes_;
  std::vector<TimedUpdate*> due_;
  std::vector<WitnessEvent> witnesses_;
  std::vector<InitializationUpdate> initialization_updates_;
  std::vector<int> pending_witness_updates_;  // triggered at the last step end, run at the next step start
  WitnessSearch time_only_witnesses_;
  std::uint64_t integrator_inputs_version_ = 0;
  bool initialized_ = false;
  bool publish_at_initialization_ = true;
  bool measure_update_time_ = false;
  long integrator_steps_offset_ = 0;
  long derivative_evaluations_offset_ = 0;
  SimulatorStatistics statistics_;
};

}  // namespace rcdpr::systems
