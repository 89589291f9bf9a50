#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/config/cdpr_config.h"
#include "optim/prior_config.h"
#include "optim/slider_prior_block.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::optim {

// Starts an episode of `loop` (ClosedLoop::PrepareEpisode) with the sliders at `initial_sliders_m`,
// and hands them to the slider slot's SliderPriorBlock, if it holds one, so that its first solve is
// warm.
void PrepareEpisode(const cdpr::ClosedLoop& loop, systems::Context* context, std::uint64_t seed,
                    const Eigen::Vector4d& initial_sliders_m);

// The paper's initial-point optimisation for the reference `loop` draws for `seed`: the cold prior
// at its first desired pose.
Eigen::Vector4d SolveInitialPoint(const cdpr::ClosedLoop& loop, std::uint64_t seed, InitialPointOptimizer* optimizer);

// One closed-loop run of the model-based controller (computed torque) on the reference of `seed`,
// with the sliders fixed at 0 (`priors` false) or following the slider priors from the
// initial-point optimum: what the priors buy in closed loop. Returns the run's log.
systems::VectorLog RunComputedTorqueEpisode(const cdpr::CdprConfig& config, const PriorConfig& prior_config,
                                            bool priors, std::uint64_t seed);

}  // namespace rcdpr::optim
