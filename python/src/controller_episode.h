#pragma once

// One registered controller on the reference of one seed, as `rcdpr simulate` runs it: the
// configuration, the controller (with its slider block swapped as --sliders says), its trained
// actors, the initial-point optimiser, the reference and the simulation, kept together because
// each refers to the ones before it. What rcdpr.experiments.ControllerEpisode wraps.

#include <cstdint>
#include <string>

#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/controller_run.h"
#include "experiments/controllers/shared_reference.h"
#include "experiments/controllers/slider_swap.h"
#include "experiments/controllers/trained_actors.h"
#include "optim/slider_prior_block.h"

namespace rcdpr::python {

class ControllerEpisode {
 public:
  // Throws as simulate does: an unknown controller or slider swap, a missing or mismatched actor.
  ControllerEpisode(const experiments::ControllerRegistry& registry, const std::string& controller,
                    const experiments::ExperimentConfig& config, const std::string& policies, std::uint64_t seed,
                    bool measurement_noise, experiments::SliderSwap sliders);
  ControllerEpisode(const ControllerEpisode&) = delete;
  ControllerEpisode& operator=(const ControllerEpisode&) = delete;

  experiments::ControllerSimulation& simulation() { return simulation_; }
  const experiments::SharedReference& reference() const { return reference_; }

 private:
  experiments::ExperimentConfig config_;
  experiments::ControllerDefinition definition_;
  experiments::TrainedActors actors_;
  optim::InitialPointOptimizer initial_point_;
  cdpr::ClosedLoop probe_;
  experiments::SharedReference reference_;
  experiments::ControllerSimulation simulation_;
};

}  // namespace rcdpr::python
