#include "experiments/controllers/controller_resources.h"

#include <algorithm>
#include <stdexcept>

#include "cdpr/controllers/computed_torque_controller.h"
#include "cdpr/controllers/integral_computed_torque_controller.h"
#include "optim/slider_prior_block.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/sequence_source.h"

namespace rcdpr::experiments {

ControllerResources::ControllerResources(const ExperimentConfig& config, const ControllerDefinition& controller,
                                         const TrainedActors& actors, const optim::SliderPriorSchedule* priors)
    : config_(config), controller_(controller), actors_(actors), priors_(priors), model_(config.cdpr.robot) {}

const learning::ActorPolicy& ControllerResources::actor(const std::string& file) const {
  const auto& declared = controller_.needs.actors;
  if (std::none_of(declared.begin(), declared.end(), [&](const ActorFile& a) { return a.file == file; })) {
    throw std::logic_error("controller '" + controller_.name + "' uses the actor '" + file +
                           "' but does not declare it in ControllerNeeds::actors");
  }
  return actors_.Get(file);
}

std::unique_ptr<cdpr::PolicyBlock> ControllerResources::MakePolicyBlock(const std::string& file,
                                                                        const std::string& block_name) const {
  const learning::ActorPolicy& policy = actor(file);
  return std::make_unique<cdpr::PolicyBlock>(policy, model_, cdpr::ActionOutputsOf(actors_.AgentOf(file)),
                                             control_period_s(), block_name);
}

std::unique_ptr<systems::System> ControllerResources::MakeSliderPriors() const {
  if (!controller_.needs.slider_priors) {
    throw std::logic_error("controller '" + controller_.name +
                           "' uses the slider priors but does not declare ControllerNeeds::slider_priors");
  }
  if (priors_ == nullptr) return std::make_unique<optim::SliderPriorBlock>(model_, config_.prior, control_period_s());
  played_back_priors_ = true;
  auto playback = std::make_unique<systems::SequenceSource>("slider_command", priors_->sliders_m, control_period_s(),
                                                            priors_->initial_sliders_m);
  playback->set_name("slider_prior");
  return playback;
}

std::unique_ptr<systems::System> ControllerResources::MakeFixedSliders(const Eigen::Vector4d& positions_m) const {
  auto fixed = std::make_unique<systems::ConstantVectorSource>(positions_m);
  fixed->set_name("fixed_sliders");
  return fixed;
}

std::unique_ptr<systems::System> ControllerResources::MakeComputedTorque() const {
  return std::make_unique<cdpr::ComputedTorqueController>(model_, config_.cdpr.controller, control_period_s());
}

std::unique_ptr<systems::System> ControllerResources::MakeIntegralComputedTorque() const {
  return std::make_unique<cdpr::IntegralComputedTorqueController>(model_, config_.cdpr.controller, control_period_s());
}

}  // namespace rcdpr::experiments
