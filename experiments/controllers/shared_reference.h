#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/model/bezier_trajectory.h"
#include "experiments/config/experiment_config.h"
#include "optim/slider_prior_block.h"
#include "optim/slider_prior_schedule.h"

namespace rcdpr::experiments {

// One seeded reference as every controller of an experiment sees it: its trajectory and duration,
// the initial-point sliders (the cold prior at the start pose) and the Ipopt priors along it from
// there, each computed on first use and then shared. Controllers that declare the priors share one
// solve: the priors depend on the desired poses only, and played back by a SequenceSource they give
// the online SliderPriorBlock's simulation exactly (optim's tests pin this).
class SharedReference {
 public:
  // `probe`: any closed loop of `config` (it draws the reference for the seed, as every closed loop
  // of `config` does); `initial_point` solves the initial point, and must outlive this object.
  SharedReference(const ExperimentConfig& config, const cdpr::ClosedLoop& probe, std::uint64_t seed,
                  optim::InitialPointOptimizer* initial_point);

  std::uint64_t seed() const { return seed_; }
  double duration_s() const { return duration_s_; }
  const cdpr::BezierTrajectory& trajectory() const { return *reference_; }
  const Eigen::Vector4d& InitialSliders();
  // The priors along the reference from the initial-point sliders.
  const optim::SliderPriorSchedule& Priors();

 private:
  const ExperimentConfig& config_;
  std::uint64_t seed_;
  optim::InitialPointOptimizer* initial_point_;
  std::optional<cdpr::BezierTrajectory> reference_;
  double duration_s_ = 0.0;
  std::optional<Eigen::Vector4d> initial_sliders_;
  std::optional<optim::SliderPriorSchedule> priors_;
};

// A closed loop of `config` with both controller slots left open and no log: the probe that
// SharedReference draws references with.
cdpr::ClosedLoop MakeReferenceProbe(const ExperimentConfig& config);

}  // namespace rcdpr::experiments
