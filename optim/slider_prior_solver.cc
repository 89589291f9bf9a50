#include "optim/slider_prior_solver.h"

#include <algorithm>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <IpSolveStatistics.hpp>

#include "optim/global_slider_search.h"

namespace rcdpr::optim {
namespace {

// Ipopt's linear solver, Debian's sequential MUMPS, keeps Fortran module state: two solves at once
// in one process corrupt it (seen: "Attempt to DEALLOCATE unallocated 'load_flops'"). Every use of
// an Ipopt application is serialised through this lock; everything else runs in parallel.
std::mutex& IpoptLock() {
  static std::mutex lock;
  return lock;
}

// Initial barrier parameters: Ipopt's default for cold starts, a small one for warm starts.
constexpr double kColdBarrier = 0.1;
constexpr double kWarmBarrier = 1e-6;

std::string StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt status " + std::to_string(static_cast<int>(status));
  }
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeApplication(const PriorConfig& config) {
  const std::lock_guard<std::mutex> guard(IpoptLock());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application = IpoptApplicationFactory();
  Ipopt::OptionsList& options = *application->Options();
  options.SetStringValue("sb", "yes");  // no banner
  options.SetIntegerValue("print_level", 0);
  options.SetNumericValue("tol", config.ipopt_tolerance);
  options.SetNumericValue("constr_viol_tol", config.ipopt_tolerance);
  options.SetIntegerValue("max_iter", config.ipopt_max_iterations);
  // Start close to the given sliders (often at a rail end) rather than pushed 1% inside.
  options.SetNumericValue("bound_push", 1e-6);
  options.SetNumericValue("bound_frac", 1e-6);
  options.SetNumericValue("warm_start_bound_push", 1e-9);
  options.SetNumericValue("warm_start_bound_frac", 1e-9);
  options.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  // MUMPS' default 1000% workspace reserve costs more than the tiny factorisations themselves.
  options.SetIntegerValue("mumps_mem_percent", 5);
  if (application->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("SliderPriorSolver: Ipopt failed to initialise");
  }
  return application;
}

}  // namespace

SliderPriorSolver::SliderPriorSolver(const cdpr::CdprModel& model, const PriorConfig& config)
    : model_(model), config_(config), application_(MakeApplication(config)) {}

SliderPriorSolver::SliderPriorSolver(const SliderPriorSolver& other)
    : model_(other.model_), config_(other.config_), application_(MakeApplication(other.config_)) {}

SliderPrior SliderPriorSolver::Describe(const SliderQuality& quality, const Eigen::Vector4d& sliders) const {
  SliderPrior prior;
  prior.sliders_m = sliders;
  const cdpr::PoseQuality q = quality.Quality(sliders);
  prior.kappa = q.kappa;
  prior.lambda = q.lambda;
  prior.objective = quality.weights().kappa * q.kappa + quality.weights().lambda * q.lambda;
  return prior;
}

SliderPriorSolver::Polished SliderPriorSolver::Polish(const SliderQuality& quality, const Eigen::Vector4d& start,
                                                      const SliderPriorProblem::Multipliers* warm_start) {
  // Require wrench feasibility when the start already has it.
  const double kappa_bound = quality.Quality(start).kappa > 0.0 ? 0.0 : -1.0;
  // A warm start reuses the multipliers of the solution it starts from and begins with a small
  // barrier parameter, so that a start near the optimum stays near it (a cold interior-point start
  // would first move away).
  Ipopt::OptionsList& options = *application_->Options();
  const bool warm = warm_start != nullptr;
  options.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  options.SetNumericValue("mu_init", warm ? kWarmBarrier : kColdBarrier);
  options.SetStringValue("mu_strategy", warm ? "monotone" : "adaptive");
  const std::lock_guard<std::mutex> guard(IpoptLock());
  const bool first_solve = IsNull(problem_);
  if (first_solve) {
    problem_ = new SliderPriorProblem(quality, start, kappa_bound);
  } else {
    problem_->Reset(quality, start, kappa_bound);
  }
  if (warm) problem_->SetStartMultipliers(*warm_start);
  const Ipopt::ApplicationReturnStatus status =
      first_solve ? application_->OptimizeTNLP(GetRawPtr(problem_)) : application_->ReOptimizeTNLP(GetRawPtr(problem_));
  const SliderPriorProblem* problem = GetRawPtr(problem_);
  const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  const Eigen::Vector4d sliders = converged ? Eigen::Vector4d(problem->solution().head<4>()) : start;
  Polished polished;
  polished.prior = Describe(quality, sliders);
  polished.prior.converged = converged;
  polished.prior.solver = "ipopt";
  polished.prior.status = StatusName(status);
  const auto statistics = application_->Statistics();
  polished.prior.iterations = IsValid(statistics) ? statistics->IterationCount() : 0;
  if (converged) polished.multipliers = problem->multipliers();
  return polished;
}

SliderPriorSolver::Polished SliderPriorSolver::PolishWarm(const SliderQuality& quality, const Eigen::Vector4d& start,
                                                          const SliderPriorProblem::Multipliers& warm_start) {
  // As Polish poses it: wrench feasibility required when the start has it.
  const double kappa_bound = quality.Quality(start).kappa > 0.0 ? 0.0 : -1.0;
  if (IsNull(warm_problem_)) {
    warm_problem_ = new SliderPriorProblem(quality, start, kappa_bound);
  } else {
    warm_problem_->Reset(quality, start, kappa_bound);
  }
  const WarmInteriorPoint::Result solved = WarmInteriorPoint(config_.ipopt_tolerance, config_.ipopt_max_iterations)
                                               .Solve(GetRawPtr(warm_problem_), warm_start);
  Polished polished;
  polished.prior = Describe(quality, solved.converged ? Eigen::Vector4d(solved.x.head<4>()) : start);
  polished.prior.converged = solved.converged;
  polished.prior.solver = "interior point";
  polished.prior.iterations = solved.iterations;
  polished.prior.status = solved.status;
  if (solved.converged) polished.multipliers = solved.multipliers;
  return polished;
}

SliderPriorSolver::Polished SliderPriorSolver::Cold(const SliderQuality& quality) {
  // Candidates of the global stage at least this far apart (in slider space) lie in different basins.
  constexpr double kCandidateSeparationM = 0.1;
  const GlobalSearchResult global =
      SearchSlidersGlobally(quality, config_.global_evaluations, config_.global_starts, kCandidateSeparationM);
  Polished best;
  best.prior = Describe(quality, global.candidates.front().sliders_m);
  best.prior.solver = "global stage";
  best.prior.status = "global stage only";
  for (const auto& candidate : global.candidates) {
    Polished polished = Polish(quality, candidate.sliders_m, nullptr);
    if (polished.prior.converged && polished.prior.objective > best.prior.objective) best = std::move(polished);
  }
  best.prior.used_global_search = true;
  best.prior.converged = true;  // the global point stands when no polish improved on it
  return best;
}

SliderPrior SliderPriorSolver::Return(const SliderQuality& quality, Polished solved) {
  // No prior is worse than the fixed robot's sliders (pi1's: at 0, inside the travel), whatever the
  // solvers found (a travel far larger than the frame once left the global stage below them).
  const cdpr::CdprParameters& robot = model_.parameters();
  const Eigen::Vector4d fixed = Eigen::Vector4d::Constant(std::clamp(0.0, robot.slider_min_m, robot.slider_max_m));
  SliderPrior at_fixed = Describe(quality, fixed);
  if (at_fixed.objective > solved.prior.objective) {
    at_fixed.converged = true;
    at_fixed.used_global_search = solved.prior.used_global_search;
    at_fixed.solver = "fixed sliders";
    at_fixed.status = "no solver found a point better than the fixed sliders (" + solved.prior.solver + ": " +
                      solved.prior.status + ")";
    solved = Polished{at_fixed, std::nullopt};
  }
  warm_start_ = std::move(solved.multipliers);
  last_objective_ = solved.prior.objective;
  return std::move(solved.prior);
}

namespace {

SliderPrior NotFinite() {
  SliderPrior prior;
  prior.status = "the desired pose or the warm start is not finite";
  prior.sliders_m.setConstant(std::numeric_limits<double>::quiet_NaN());
  return prior;
}

}  // namespace

SliderPrior SliderPriorSolver::SolveCold(const Eigen::Vector3d& pose) {
  if (!pose.allFinite()) return NotFinite();
  const SliderQuality quality(model_, pose, config_.weights);
  warm_solves_since_check_ = 0;
  return Return(quality, Cold(quality));
}

SliderPrior SliderPriorSolver::SolveWarm(const Eigen::Vector3d& pose, const Eigen::Vector4d& previous_sliders_m) {
  if (!pose.allFinite() || !previous_sliders_m.allFinite()) return NotFinite();
  const SliderQuality quality(model_, pose, config_.weights);
  Polished solved;
  if (warm_start_ && config_.warm_solver == PriorConfig::WarmSolver::kInteriorPoint) {
    solved = PolishWarm(quality, previous_sliders_m, *warm_start_);
  }
  if (!solved.prior.converged) solved = Polish(quality, previous_sliders_m, warm_start_ ? &*warm_start_ : nullptr);
  ++warm_solves_since_check_;
  const bool dropped = solved.prior.objective < last_objective_ - config_.quality_drop;
  const bool check_due = config_.global_check_every > 0 && warm_solves_since_check_ >= config_.global_check_every;
  if (!solved.prior.converged || dropped || check_due) {
    Polished global = Cold(quality);
    if (global.prior.objective > solved.prior.objective || !solved.prior.converged) solved = std::move(global);
    warm_solves_since_check_ = 0;
  }
  return Return(quality, std::move(solved));
}

SliderPrior SliderPriorSolver::Polish(const Eigen::Vector3d& pose, const Eigen::Vector4d& start) {
  const SliderQuality quality(model_, pose, config_.weights);
  return Polish(quality, start, nullptr).prior;
}

}  // namespace rcdpr::optim
