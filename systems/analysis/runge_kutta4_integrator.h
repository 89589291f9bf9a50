#pragma once

#include <Eigen/Core>

#include "systems/analysis/integrator.h"

namespace rcdpr::systems {

// The classic fixed-step fourth-order Runge-Kutta method, as a reference for tests and for fast
// fixed-budget simulation. An interval [t0, t1] is split into ceil((t1 - t0) / max_step_s) equal
// steps, so step ends fall on interval ends without drift. With witnesses, it evaluates them after
// each step; when one triggered, it bisects the step (one RK4 step of the shorter length from the
// step's start state per trial) until the bracket is at most witness_time_tolerance_s wide, and
// stops at its right end. The crossing time is then exact to that tolerance relative to the RK4
// solution (whose own error is that of the step).
class RungeKutta4Integrator final : public Integrator {
 public:
  RungeKutta4Integrator(const System& system, double max_step_s, double witness_time_tolerance_s);

  void Reset(const Context& context) override;
  IntegrationResult IntegrateTo(Context* context, double end_time_s) override;
  long num_steps() const override { return num_steps_; }

 private:
  // One RK4 step of length h from (time_s, x_), in place.
  void Step(Context* context, double time_s, double h);

  double max_step_s_;
  double witness_time_tolerance_s_;
  long num_steps_ = 0;
  Eigen::VectorXd x_, step_start_, stage_, k1_, k2_, k3_, k4_;
};

}  // namespace rcdpr::systems
