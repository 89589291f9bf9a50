#include "systems/analysis/runge_kutta4_integrator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

RungeKutta4Integrator::RungeKutta4Integrator(const System& system, double max_step_s, double witness_time_tolerance_s)
    : Integrator(system), max_step_s_(max_step_s), witness_time_tolerance_s_(witness_time_tolerance_s) {
  if (!(std::isfinite(max_step_s) && max_step_s > 0.0)) {
    throw std::invalid_argument("RungeKutta4Integrator: the step must be finite and > 0 s, got " +
                                std::to_string(max_step_s));
  }
  if (!(std::isfinite(witness_time_tolerance_s) && witness_time_tolerance_s > 0.0)) {
    throw std::invalid_argument("RungeKutta4Integrator: the witness time tolerance must be finite and > 0 s, got " +
                                std::to_string(witness_time_tolerance_s));
  }
}

void RungeKutta4Integrator::Reset(const Context& context) {
  const Eigen::Index n = context.num_continuous_states();
  for (Eigen::VectorXd* v : {&x_, &step_start_, &stage_, &k1_, &k2_, &k3_, &k4_}) v->resize(n);
}

void RungeKutta4Integrator::Step(Context* context, double time_s, double h) {
  EvalDerivatives(context, time_s, x_, k1_);
  stage_ = x_ + 0.5 * h * k1_;
  EvalDerivatives(context, time_s + 0.5 * h, stage_, k2_);
  stage_ = x_ + 0.5 * h * k2_;
  EvalDerivatives(context, time_s + 0.5 * h, stage_, k3_);
  stage_ = x_ + h * k3_;
  EvalDerivatives(context, time_s + h, stage_, k4_);
  x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  ++num_steps_;
}

IntegrationResult RungeKutta4Integrator::IntegrateTo(Context* context, double end_time_s) {
  const double start_time_s = context->get_time();
  const double span_s = end_time_s - start_time_s;
  if (span_s <= 0.0) return Reached(start_time_s);
  // The 1e-9 keeps an interval that is a whole number of steps (up to rounding) at that number.
  const long num_substeps = std::max(1L, static_cast<long>(std::ceil(span_s / max_step_s_ - 1e-9)));
  const double h = span_s / static_cast<double>(num_substeps);
  x_ = context->get_continuous_state();
  if (witness_search_.empty()) {
    for (long i = 0; i < num_substeps; ++i) Step(context, start_time_s + static_cast<double>(i) * h, h);
    context->SetTimeAndContinuousState(end_time_s, x_);
    return Reached(end_time_s);
  }
  witness_search_.EvaluateStart();
  for (long i = 0; i < num_substeps; ++i) {
    const double t = start_time_s + static_cast<double>(i) * h;
    const double step_end_s = i + 1 == num_substeps ? end_time_s : start_time_s + static_cast<double>(i + 1) * h;
    step_start_ = x_;
    Step(context, t, h);
    context->SetTimeAndContinuousState(step_end_s, x_);
    if (witness_search_.EvaluateEnd()) {
      const double reached_s = witness_search_.Bisect(t, step_end_s, witness_time_tolerance_s_, [&](double time_s) {
        x_ = step_start_;
        Step(context, t, time_s - t);
        context->SetTimeAndContinuousState(time_s, x_);
      });
      return {reached_s, witness_search_.triggered()};
    }
    witness_search_.EndBecomesStart();
  }
  return Reached(end_time_s);
}

}  // namespace rcdpr::systems
