#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>
#include <vector>

#include "systems/analysis/integrator.h"

namespace rcdpr::systems {

// SUNDIALS CVODE (variable order, variable step) integrating the continuous state of a Context:
// BDF with Newton iteration and a dense linear solver for stiff systems, or Adams-Moulton with
// fixed-point iteration for non-stiff ones. IntegrateTo lets CVODE step past its end time and
// interpolates the state there: an event that changes nothing the derivatives see then costs an
// interpolation rather than a forced step, and one that does change something makes the simulator
// Reset from the interpolated state (steps past it are discarded). The BDF Jacobian is a forward
// difference quotient computed here rather than by SUNDIALS, whose own allocates on every use.
// CVODE failures become std::runtime_error carrying the flag name and the time.
//
// Witnesses are CVODE's root functions (CVodeRootInit, with CVodeSetRootDirection for their
// directions): IntegrateTo stops at the first root CVODE finds before the end time, at the right
// end of CVODE's final bracket (where the witness has its new sign; the bracket is about
// 100 * machine epsilon * (|t| + |h|) wide), with the interpolated state there. CVODE keeps the
// root function's value at the time it last returned; when an event between two IntegrateTo calls
// changed a witness's value there (a discrete update that the derivatives do not see), the
// integrator reinitialises CVODE so that the crossing is searched from the new value. Without
// witnesses none of this is called.

class CvodeIntegrator final : public Integrator {
 public:
  enum class Method { kBdf, kAdams };
  struct Settings {
    Method method = Method::kBdf;
    double relative_tolerance = 1e-6;
    double absolute_tolerance = 1e-8;
    double max_step_s = 0.0;  // 0: no limit
    long max_steps_per_interval = 100000;
  };

  CvodeIntegrator(const System& system, const Settings& settings);
  ~CvodeIntegrator() override;

  void Reset(const Context& context) override;
  IntegrationResult IntegrateTo(Context* context, double end_time_s) override;
  long num_steps() const override;

 private:
  static int RightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static int DifferenceQuotientJacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user_data,
                                        N_Vector perturbed, N_Vector perturbed_derivatives, N_Vector unused);
  static int RootFunction(sunrealtype t, N_Vector y, sunrealtype* values, void* user_data);
  static void KeepErrorMessage(int code, const char* module, const char* function, char* message, void* user_data);
  void Create(const Context& context);
  void InitRootFinding(double t0);
  // Whether a witness's value at the context's time differs from the one CVODE last saw there.
  bool WitnessesMovedSinceLastReturn();
  void Check(int flag, const char* call, double time_s) const;
  void FreeAll();

  Settings settings_;
  SUNContext sundials_context_ = nullptr;
  void* cvode_memory_ = nullptr;
  N_Vector state_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  SUNNonlinearSolver nonlinear_solver_ = nullptr;
  long size_ = -1;
  long steps_before_reset_ = 0;
  Context* active_context_ = nullptr;
  std::exception_ptr callback_error_;
  std::string last_cvode_message_;
  // Root finding: the witnesses CVODE was set up for, their directions and root flags for CVODE,
  // the values the root function last returned (at last_witness_time_s_), and whether CVODE
  // evaluates them afresh at the start of its next call (after an initialisation or a root).
  int num_root_functions_ = 0;
  std::vector<int> root_directions_;
  std::vector<int> roots_found_;
  std::vector<int> triggered_;
  Eigen::VectorXd last_witness_values_;
  Eigen::VectorXd current_witness_values_;
  double last_witness_time_s_ = 0.0;
  bool cvode_evaluates_witnesses_at_start_ = true;
};

}  // namespace rcdpr::systems
