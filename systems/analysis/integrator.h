#pragma once

#include <vector>

#include <Eigen/Core>

#include "systems/analysis/witness_search.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

// Where Integrator::IntegrateTo stopped: at its end time, or earlier, just after the first witness
// crossing (see WitnessSearch), `triggered` then naming the witnesses that triggered there
// (indices into the list given to SetWitnesses; empty at the end time). `triggered` is the
// integrator's storage, valid until its next IntegrateTo.
struct IntegrationResult {
  double time_s;
  const std::vector<int>& triggered;
};

// Integrates the continuous state of a root Context between the simulator's event times. Writes
// time and state back through Context::SetTimeAndContinuousState, which does not count as an
// outside change, so the simulator can tell when a discrete update (or the user) changed what the
// derivatives see and the integrator must be reset. Given witness functions, it also stops at
// their first crossing.
class Integrator {
 public:
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;
  virtual ~Integrator() = default;

  // Takes the context's time and continuous state as a fresh initial condition (drops history).
  virtual void Reset(const Context& context) = 0;
  // The witnesses to watch (their contexts inside the root context integrated); none by default.
  // Takes effect at the next Reset.
  void SetWitnesses(std::vector<ContextWitness> witnesses) { witness_search_.SetWitnesses(std::move(witnesses)); }
  // Integrates from the context's time to `end_time_s`, or to the first witness crossing before
  // it; on return the context holds the state at exactly the time reached.
  virtual IntegrationResult IntegrateTo(Context* context, double end_time_s) = 0;
  // Internal integration steps taken so far.
  virtual long num_steps() const = 0;
  long num_derivative_evaluations() const { return num_derivative_evaluations_; }

 protected:
  explicit Integrator(const System& system) : system_(system) {}

  // Sets (time, state) in `context` and writes the time derivatives into `derivatives`; throws
  // std::runtime_error, naming the time and state index, when a derivative is not finite.
  void EvalDerivatives(Context* context, double time_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                       Eigen::Ref<Eigen::VectorXd> derivatives);

  // The result of an integration that reached `time_s` without a witness crossing.
  IntegrationResult Reached(double time_s) const { return {time_s, none_triggered_}; }

  const System& system_;
  WitnessSearch witness_search_;

 private:
  const std::vector<int> none_triggered_;
  long num_derivative_evaluations_ = 0;
};

}  // namespace rcdpr::systems
