#include "python/src/controller_episode.h"

namespace rcdpr::python {
namespace {

experiments::ControllerSimulationOptions SimulateOptions(bool measurement_noise) {
  experiments::ControllerSimulationOptions options;
  options.measurement_noise = measurement_noise;
  options.play_back_shared_priors = false;  // one simulation solves its priors online, as simulate does
  return options;
}

}  // namespace

ControllerEpisode::ControllerEpisode(const experiments::ControllerRegistry& registry, const std::string& controller,
                                     const experiments::ExperimentConfig& config, const std::string& policies,
                                     std::uint64_t seed, bool measurement_noise, experiments::SliderSwap sliders)
    : config_(config),
      definition_(experiments::WithSliders(registry.Get(controller), sliders)),
      actors_(experiments::TrainedActors::Load(policies, {&definition_}, config_)),
      initial_point_(cdpr::CdprModel(config_.cdpr.robot), config_.prior),
      probe_(experiments::MakeReferenceProbe(config_)),
      reference_(config_, probe_, seed, &initial_point_),
      simulation_(definition_, config_, actors_, &reference_, SimulateOptions(measurement_noise)) {}

}  // namespace rcdpr::python
