#pragma once

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

// Integrates the continuous state of a root Context between the simulator's event times. Writes
// time and state back through Context::SetTimeAndContinuousState, which does not count as an
// outside change, so the simulator can tell when a discrete update (or the user) changed what the
// derivatives see and the integrator must be reset.
class Integrator {
 public:
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;
  virtual ~Integrator() = default;

  // Takes the context's time and continuous state as a fresh initial condition (drops history).
  virtual void Reset(const Context& context) = 0;
  // Integrates from the context's time to `end_time_s`; on return the context holds the state at
  // exactly that time.
  virtual void IntegrateTo(Context* context, double end_time_s) = 0;
  // Internal integration steps taken so far.
  virtual long num_steps() const = 0;
  long num_derivative_evaluations() const { return num_derivative_evaluations_; }

 protected:
  explicit Integrator(const System& system) : system_(system) {}

  // Sets (time, state) in `context` and writes the time derivatives into `derivatives`; throws
  // std::runtime_error, naming the time and state index, when a derivative is not finite.
  void EvalDerivatives(Context* context, double time_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                       Eigen::Ref<Eigen::VectorXd> derivatives);

  const System& system_;

 private:
  long num_derivative_evaluations_ = 0;
};

}  // namespace rcdpr::systems
