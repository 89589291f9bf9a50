#include "systems/analysis/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

CvodeIntegrator::CvodeIntegrator(const System& system, const Settings& settings)
    : Integrator(system), settings_(settings) {
  const bool tolerances_ok = settings.relative_tolerance > 0.0 && settings.absolute_tolerance > 0.0 &&
                             std::isfinite(settings.relative_tolerance) && std::isfinite(settings.absolute_tolerance);
  if (!tolerances_ok || !(settings.max_step_s >= 0.0) || settings.max_steps_per_interval <= 0) {
    std::ostringstream message;
    message << "CvodeIntegrator: needs relative and absolute tolerances > 0, max step >= 0 s and max steps > 0; got "
            << settings.relative_tolerance << ", " << settings.absolute_tolerance << ", " << settings.max_step_s
            << " s, " << settings.max_steps_per_interval;
    throw std::invalid_argument(message.str());
  }
}

CvodeIntegrator::~CvodeIntegrator() { FreeAll(); }

void CvodeIntegrator::FreeAll() {
  if (cvode_memory_ != nullptr) CVodeFree(&cvode_memory_);
  if (nonlinear_solver_ != nullptr) SUNNonlinSolFree(nonlinear_solver_);
  if (linear_solver_ != nullptr) SUNLinSolFree(linear_solver_);
  if (jacobian_ != nullptr) SUNMatDestroy(jacobian_);
  if (state_ != nullptr) N_VDestroy(state_);
  if (sundials_context_ != nullptr) SUNContext_Free(&sundials_context_);
  cvode_memory_ = nullptr;
  nonlinear_solver_ = nullptr;
  linear_solver_ = nullptr;
  jacobian_ = nullptr;
  state_ = nullptr;
  sundials_context_ = nullptr;
  num_root_functions_ = 0;
}

void CvodeIntegrator::Check(int flag, const char* call, double time_s) const {
  if (flag >= 0) return;
  char* name = CVodeGetReturnFlagName(flag);
  std::ostringstream message;
  message.precision(17);
  message << "CvodeIntegrator: " << call << " failed with " << (name != nullptr ? name : "an unknown flag") << " ("
          << flag << ") at t = " << time_s << " s while integrating system '" << system_.get_name() << "'";
  if (!last_cvode_message_.empty()) message << ": " << last_cvode_message_;
  std::free(name);
  throw std::runtime_error(message.str());
}

void CvodeIntegrator::Create(const Context& context) {
  FreeAll();
  size_ = context.num_continuous_states();
  const double t0 = context.get_time();
  if (SUNContext_Create(nullptr, &sundials_context_) != 0) {
    throw std::runtime_error("CvodeIntegrator: SUNContext_Create failed");
  }
  state_ = N_VNew_Serial(size_, sundials_context_);
  const bool bdf = settings_.method == Method::kBdf;
  cvode_memory_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sundials_context_);
  if (state_ == nullptr || cvode_memory_ == nullptr) throw std::runtime_error("CvodeIntegrator: allocation failed");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(state_), size_) = context.get_continuous_state();
  Check(CVodeInit(cvode_memory_, &CvodeIntegrator::RightHandSide, t0, state_), "CVodeInit", t0);
  Check(CVodeSetUserData(cvode_memory_, this), "CVodeSetUserData", t0);
  Check(CVodeSetErrHandlerFn(cvode_memory_, &CvodeIntegrator::KeepErrorMessage, this), "CVodeSetErrHandlerFn", t0);
  Check(CVodeSStolerances(cvode_memory_, settings_.relative_tolerance, settings_.absolute_tolerance),
        "CVodeSStolerances", t0);
  Check(CVodeSetMaxNumSteps(cvode_memory_, settings_.max_steps_per_interval), "CVodeSetMaxNumSteps", t0);
  if (settings_.max_step_s > 0.0) Check(CVodeSetMaxStep(cvode_memory_, settings_.max_step_s), "CVodeSetMaxStep", t0);
  if (bdf) {
    jacobian_ = SUNDenseMatrix(size_, size_, sundials_context_);
    linear_solver_ = SUNLinSol_Dense(state_, jacobian_, sundials_context_);
    Check(CVodeSetLinearSolver(cvode_memory_, linear_solver_, jacobian_), "CVodeSetLinearSolver", t0);
    Check(CVodeSetJacFn(cvode_memory_, &CvodeIntegrator::DifferenceQuotientJacobian), "CVodeSetJacFn", t0);
  } else {
    nonlinear_solver_ = SUNNonlinSol_FixedPoint(state_, 0, sundials_context_);
    Check(CVodeSetNonlinearSolver(cvode_memory_, nonlinear_solver_), "CVodeSetNonlinearSolver", t0);
  }
  if (!witness_search_.empty()) InitRootFinding(t0);
}

void CvodeIntegrator::InitRootFinding(double t0) {
  const int n = static_cast<int>(witness_search_.witnesses().size());
  root_directions_.resize(n);
  for (int i = 0; i < n; ++i) {
    switch (witness_search_.witnesses()[i].witness->direction) {
      case WitnessDirection::kPositiveGoing: root_directions_[i] = 1; break;
      case WitnessDirection::kNegativeGoing: root_directions_[i] = -1; break;
      case WitnessDirection::kCrossesZero: root_directions_[i] = 0; break;
    }
  }
  roots_found_.assign(n, 0);
  triggered_.clear();
  triggered_.reserve(n);
  last_witness_values_.resize(n);
  current_witness_values_.resize(n);
  Check(CVodeRootInit(cvode_memory_, n, &CvodeIntegrator::RootFunction), "CVodeRootInit", t0);
  Check(CVodeSetRootDirection(cvode_memory_, root_directions_.data()), "CVodeSetRootDirection", t0);
  // A witness that is zero at the start is left out until it moves away from zero: expected
  // (a crossing that just happened), so no warning.
  Check(CVodeSetNoInactiveRootWarn(cvode_memory_), "CVodeSetNoInactiveRootWarn", t0);
  num_root_functions_ = n;
  cvode_evaluates_witnesses_at_start_ = true;
}

void CvodeIntegrator::Reset(const Context& context) {
  if (cvode_memory_ == nullptr || size_ != context.num_continuous_states() ||
      num_root_functions_ != static_cast<int>(witness_search_.witnesses().size())) {
    Create(context);
    steps_before_reset_ = 0;
    return;
  }
  steps_before_reset_ = num_steps();
  const double t0 = context.get_time();
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(state_), size_) = context.get_continuous_state();
  Check(CVodeReInit(cvode_memory_, t0, state_), "CVodeReInit", t0);
  cvode_evaluates_witnesses_at_start_ = true;
}

bool CvodeIntegrator::WitnessesMovedSinceLastReturn() {
  if (cvode_evaluates_witnesses_at_start_) return false;
  witness_search_.Evaluate(current_witness_values_);
  return last_witness_time_s_ != active_context_->get_time() || current_witness_values_ != last_witness_values_;
}

IntegrationResult CvodeIntegrator::IntegrateTo(Context* context, double end_time_s) {
  if (cvode_memory_ == nullptr) Reset(*context);
  if (end_time_s <= context->get_time()) return Reached(context->get_time());
  active_context_ = context;
  if (num_root_functions_ > 0 && WitnessesMovedSinceLastReturn()) Reset(*context);
  callback_error_ = nullptr;
  last_cvode_message_.clear();
  sunrealtype reached = context->get_time();
  const int flag = CVode(cvode_memory_, end_time_s, state_, &reached, CV_NORMAL);
  active_context_ = nullptr;
  if (callback_error_) std::rethrow_exception(callback_error_);
  Check(flag, "CVode", reached);
  const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(state_), size_);
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(cvode_memory_, roots_found_.data()), "CVodeGetRootInfo", reached);
    triggered_.clear();
    for (int i = 0; i < num_root_functions_; ++i) {
      if (roots_found_[i] != 0) triggered_.push_back(i);
    }
    context->SetTimeAndContinuousState(reached, state);
    cvode_evaluates_witnesses_at_start_ = true;
    return {reached, triggered_};
  }
  context->SetTimeAndContinuousState(end_time_s, state);
  cvode_evaluates_witnesses_at_start_ = false;
  return Reached(end_time_s);
}

long CvodeIntegrator::num_steps() const {
  long steps = 0;
  if (cvode_memory_ != nullptr) CVodeGetNumSteps(cvode_memory_, &steps);
  return steps_before_reset_ + steps;
}

int CvodeIntegrator::DifferenceQuotientJacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                                                void* user_data, N_Vector perturbed, N_Vector perturbed_derivatives,
                                                N_Vector /*unused*/) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    const long n = self->size_;
    const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(y), n);
    const Eigen::Map<const Eigen::VectorXd> derivatives(N_VGetArrayPointer(fy), n);
    Eigen::Map<Eigen::VectorXd> shifted(N_VGetArrayPointer(perturbed), n);
    Eigen::Map<Eigen::VectorXd> shifted_derivatives(N_VGetArrayPointer(perturbed_derivatives), n);
    const double root_epsilon = std::sqrt(std::numeric_limits<double>::epsilon());
    shifted = state;
    for (long j = 0; j < n; ++j) {
      const double increment = root_epsilon * std::max(1.0, std::abs(state[j]));
      shifted[j] = state[j] + increment;
      self->EvalDerivatives(self->active_context_, t, shifted, shifted_derivatives);
      Eigen::Map<Eigen::VectorXd>(SM_COLUMN_D(jacobian, j), n) = (shifted_derivatives - derivatives) / increment;
      shifted[j] = state[j];
    }
    return 0;
  } catch (...) {
    self->callback_error_ = std::current_exception();
    return -1;
  }
}

int CvodeIntegrator::RootFunction(sunrealtype t, N_Vector y, sunrealtype* values, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    self->active_context_->SetTimeAndContinuousState(
        t, Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), self->size_));
    Eigen::Map<Eigen::VectorXd> witness_values(values, self->num_root_functions_);
    self->witness_search_.Evaluate(witness_values);
    self->last_witness_values_ = witness_values;
    self->last_witness_time_s_ = t;
    return 0;
  } catch (...) {
    self->callback_error_ = std::current_exception();
    return -1;
  }
}

void CvodeIntegrator::KeepErrorMessage(int /*code*/, const char* /*module*/, const char* /*function*/, char* message,
                                       void* user_data) {
  // CVODE reports here before returning its failure flag; Check() puts the text in the exception
  // instead of letting SUNDIALS print to stderr.
  static_cast<CvodeIntegrator*>(user_data)->last_cvode_message_ = message != nullptr ? message : "";
}

int CvodeIntegrator::RightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(y), self->size_);
    Eigen::Map<Eigen::VectorXd> derivatives(N_VGetArrayPointer(ydot), self->size_);
    self->EvalDerivatives(self->active_context_, t, state, derivatives);
    return 0;
  } catch (...) {
    // Exceptions must not unwind through SUNDIALS' C frames: keep it and make CVode stop.
    self->callback_error_ = std::current_exception();
    return -1;
  }
}

}  // namespace rcdpr::systems
