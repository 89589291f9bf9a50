#pragma once

#include <memory>

#include <Eigen/Core>

#include "optim/prior_config.h"
#include "optim/slider_prior_solver.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::optim {

// The numerical redundancy resolution as a controller block (pi3's and pi0's slider block): every
// control period it computes the slider prior l_s*(x_d) for the desired pose, warm-started from the
// previous one, and holds it. Ipopt failures or infeasible poses never stop a simulation: the block
// keeps its last good sliders and counts the event. Ports: input "desired_pose" (3), output
// "slider_command" (4, m, no feedthrough). State: abstract state 0, the held SliderHold; scratch 0,
// the solver and its counters (one per Context).
class SliderPriorBlock final : public systems::LeafSystem {
 public:
  struct Statistics {
    long solves = 0;
    long failures = 0;         // solves that kept the previous sliders
    long global_searches = 0;  // solves that ran the global stage
  };

  // What the block holds between updates: the last good prior, and whether there is one yet
  // (before the first solve, the next solve is cold).
  struct SliderHold {
    Eigen::Vector4d sliders_m = Eigen::Vector4d::Zero();
    bool has_solution = false;
    bool operator==(const SliderHold& other) const {
      return has_solution == other.has_solution && sliders_m == other.sliders_m;
    }
  };

  SliderPriorBlock(const cdpr::CdprModel& model, const PriorConfig& config, double control_period_s);

  // Starts the context from known optimal sliders (an initial-point optimisation), so that the first
  // update is a warm solve.
  void SetInitialSolution(systems::Context* context, const Eigen::Vector4d& sliders_m) const;
  Statistics GetStatistics(const systems::Context& context) const;

  SliderHold GetHold(const systems::Context& context) const;

  // One update of the block: the prior for `desired_pose`, warm-started from `hold` when it has a
  // solution; a failed solve keeps the last good sliders.
  static void Step(SliderPriorSolver* solver, const Eigen::Vector3d& desired_pose, SliderHold* hold,
                   Statistics* statistics);

 private:
  struct Workspace {
    std::shared_ptr<SliderPriorSolver> solver;  // the copy constructor below gives each copy its own
    Statistics statistics;
    Workspace(const cdpr::CdprModel& model, const PriorConfig& config);
    Workspace(const Workspace& other);
    Workspace& operator=(const Workspace&) = delete;
  };

  void Update(const systems::Context& context, SliderHold* hold) const;
};

// The paper's initial-point numerical optimisation: the slider prior at the first pose of an
// episode from a cold solve (global stage and Ipopt), to start the sliders there.
class InitialPointOptimizer {
 public:
  InitialPointOptimizer(const cdpr::CdprModel& model, const PriorConfig& config);
  SliderPrior Solve(const Eigen::Vector3d& pose);

 private:
  SliderPriorSolver solver_;
};

}  // namespace rcdpr::optim
