#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <IpIpoptApplication.hpp>

#include "cdpr/model/cdpr_model.h"
#include "optim/prior_config.h"
#include "optim/slider_prior_problem.h"
#include "optim/warm_interior_point.h"

namespace rcdpr::optim {

// One slider prior l_s*(x_d) and how it was found.
struct SliderPrior {
  Eigen::Vector4d sliders_m = Eigen::Vector4d::Zero();
  double kappa = -1.0;
  double lambda = -1.0;
  double objective = -1e300;  // w_kappa kappa + w_lambda lambda
  bool converged = false;     // Ipopt reported an (acceptable) optimum; for cold solves, also the global point
                              // standing when no polish improved on it
  bool used_global_search = false;
  std::string solver;  // "interior point" (WarmInteriorPoint), "ipopt" or "global stage"
  int iterations = 0;  // of that solver
  std::string status;  // the solver's return status, or why the global point was kept
};

// Computes slider priors (docs/robot_model.md, "Slider priors"): maximises the pose quality of a desired pose over
// the slider positions. Cold solves run NLopt's global stage (SearchSlidersGlobally) and polish its
// best point with Ipopt (SliderPriorProblem). Warm solves start from the previous solution and its
// multipliers: first with WarmInteriorPoint (the same problem without Ipopt's per-solve overhead,
// about a hundred times faster), then with Ipopt when it does not converge; and they fall back to
// the global stage when both fail, when the objective dropped by more than config.quality_drop,
// and every config.global_check_every solves; the better point wins. Wrench
// feasibility (kappa >= 0) is required whenever the starting point or the global stage reaches it.
// A prior is never worse than the fixed robot's sliders (at 0, inside the travel): when they are
// better than what the solvers found, they are the prior (solver "fixed sliders").
// Holds one Ipopt application: one solver per thread (copies are independent). Ipopt's linear solver
// (Debian's sequential MUMPS) has process-wide state, so solves of all solvers in a process are
// serialised by a lock; the global stage and the rest run in parallel.
class SliderPriorSolver {
 public:
  SliderPriorSolver(const cdpr::CdprModel& model, const PriorConfig& config);
  SliderPriorSolver(const SliderPriorSolver& other);
  SliderPriorSolver& operator=(const SliderPriorSolver&) = delete;

  SliderPrior SolveCold(const Eigen::Vector3d& pose);
  SliderPrior SolveWarm(const Eigen::Vector3d& pose, const Eigen::Vector4d& previous_sliders_m);
  // Ipopt alone from `start` (no fallback), for tests and benchmarks.
  SliderPrior Polish(const Eigen::Vector3d& pose, const Eigen::Vector4d& start);

  const cdpr::CdprModel& model() const { return model_; }
  const PriorConfig& config() const { return config_; }

 private:
  // A solve's prior and, when Ipopt converged, the multipliers of its solution.
  struct Polished {
    SliderPrior prior;
    std::optional<SliderPriorProblem::Multipliers> multipliers;
  };
  // Ipopt from `start`; warm (small barrier, given multipliers) when `warm_start` is set.
  Polished Polish(const SliderQuality& quality, const Eigen::Vector4d& start,
                  const SliderPriorProblem::Multipliers* warm_start);
  // WarmInteriorPoint from `start` and `warm_start`.
  Polished PolishWarm(const SliderQuality& quality, const Eigen::Vector4d& start,
                      const SliderPriorProblem::Multipliers& warm_start);
  Polished Cold(const SliderQuality& quality);
  // Records what the next warm solve starts from (the returned solution's multipliers) and returns its
  // prior, or the fixed sliders' when they are better.
  SliderPrior Return(const SliderQuality& quality, Polished solved);
  SliderPrior Describe(const SliderQuality& quality, const Eigen::Vector4d& sliders) const;

  cdpr::CdprModel model_;
  PriorConfig config_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application_;
  Ipopt::SmartPtr<SliderPriorProblem> problem_;       // created by the first solve, then re-posed
  Ipopt::SmartPtr<SliderPriorProblem> warm_problem_;  // WarmInteriorPoint's, likewise
  // The multipliers of the solution last returned; unset when it was no converged Ipopt solve.
  std::optional<SliderPriorProblem::Multipliers> warm_start_;
  double last_objective_ = -1e300;
  int warm_solves_since_check_ = 0;
};

}  // namespace rcdpr::optim
