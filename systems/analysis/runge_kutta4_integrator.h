#pragma once

#include <Eigen/Core>

#include "systems/analysis/integrator.h"

namespace rcdpr::systems {

// The classic fixed-step fourth-order Runge-Kutta method, as a reference for tests and for fast
// fixed-budget simulation. An interval [t0, t1] is split into ceil((t1 - t0) / max_step_s) equal
// steps, so step ends fall on interval ends without drift.
class RungeKutta4Integrator final : public Integrator {
 public:
  RungeKutta4Integrator(const System& system, double max_step_s);

  void Reset(const Context& context) override;
  void IntegrateTo(Context* context, double end_time_s) override;
  long num_steps() const override { return num_steps_; }

 private:
  double max_step_s_;
  long num_steps_ = 0;
  Eigen::VectorXd x_, stage_, k1_, k2_, k3_, k4_;
};

}  // namespace rcdpr::systems
