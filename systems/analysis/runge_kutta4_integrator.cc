#include "systems/analysis/runge_kutta4_integrator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

RungeKutta4Integrator::RungeKutta4Integrator(const System& system, double max_step_s)
    : Integrator(system), max_step_s_(max_step_s) {
  if (!(std::isfinite(max_step_s) && max_step_s > 0.0)) {
    throw std::invalid_argument("RungeKutta4Integrator: the step must be finite and > 0 s, got " +
                                std::to_string(max_step_s));
  }
}

void RungeKutta4Integrator::Reset(const Context& context) {
  const Eigen::Index n = context.num_continuous_states();
  for (Eigen::VectorXd* v : {&x_, &stage_, &k1_, &k2_, &k3_, &k4_}) v->resize(n);
}

void RungeKutta4Integrator::IntegrateTo(Context* context, double end_time_s) {
  const double start_time_s = context->get_time();
  const double span_s = end_time_s - start_time_s;
  if (span_s <= 0.0) return;
  // The 1e-9 keeps an interval that is a whole number of steps (up to rounding) at that number.
  const long num_substeps = std::max(1L, static_cast<long>(std::ceil(span_s / max_step_s_ - 1e-9)));
  const double h = span_s / static_cast<double>(num_substeps);
  x_ = context->get_continuous_state();
  for (long i = 0; i < num_substeps; ++i) {
    const double t = start_time_s + static_cast<double>(i) * h;
    EvalDerivatives(context, t, x_, k1_);
    stage_ = x_ + 0.5 * h * k1_;
    EvalDerivatives(context, t + 0.5 * h, stage_, k2_);
    stage_ = x_ + 0.5 * h * k2_;
    EvalDerivatives(context, t + 0.5 * h, stage_, k3_);
    stage_ = x_ + h * k3_;
    EvalDerivatives(context, t + h, stage_, k4_);
    x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    ++num_steps_;
  }
  context->SetTimeAndContinuousState(end_time_s, x_);
}

}  // namespace rcdpr::systems
