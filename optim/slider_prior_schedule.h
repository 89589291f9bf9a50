#pragma once

#include <vector>

#include <Eigen/Core>

#include "cdpr/model/bezier_trajectory.h"
#include "optim/slider_prior_block.h"

namespace rcdpr::optim {

// The slider priors l_s*(x_d) that a SliderPriorBlock computes along one reference, computed ahead
// of a simulation: the priors depend on the desired poses only, so policies that share them (pi0
// and pi3 in `rcdpr compare`) can solve them once per reference. Played back by a
// systems::SequenceSource, they give the same simulation as the block, to the last bit (tested).
struct SliderPriorSchedule {
  Eigen::Vector4d initial_sliders_m = Eigen::Vector4d::Zero();  // before the first update
  std::vector<Eigen::VectorXd> sliders_m;                       // the block's sliders after its update k
  double solve_cpu_s = 0.0;                                     // thread CPU time of all the solves
  SliderPriorBlock::Statistics statistics;
};

// The block's updates at the Simulator's event times k * control_period_s before `duration_s`
// (the events one Simulator::AdvanceTo(duration_s) fires), by a new solver as a new block has, from
// `initial_sliders_m` as SliderPriorBlock::SetInitialSolution sets them.
SliderPriorSchedule ComputeSliderPriorSchedule(const cdpr::CdprModel& model, const PriorConfig& config,
                                               const cdpr::BezierTrajectory& reference, double control_period_s,
                                               double duration_s, const Eigen::Vector4d& initial_sliders_m);

}  // namespace rcdpr::optim
