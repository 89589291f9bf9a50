#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "cdpr/learning/policy_block.h"
#include "cdpr/model/cdpr_model.h"
#include "experiments/config/experiment_config.h"
#include "experiments/controllers/controller_registry.h"
#include "experiments/controllers/trained_actors.h"
#include "optim/slider_prior_schedule.h"

namespace rcdpr::experiments {

// What a controller's factory builds its blocks from, for one run of one controller: the
// configuration, the robot model, the control period, the trained actors it declared and the
// slider priors. The Make* methods return ready blocks of the kinds the paper's policies use; a
// user's factory may as well build blocks of its own from model() and config().
class ControllerResources {
 public:
  // `priors`: the experiment's solve of the priors along this run's reference, played back by
  // MakeSliderPriors; null: MakeSliderPriors solves them online.
  ControllerResources(const ExperimentConfig& config, const ControllerDefinition& controller,
                      const TrainedActors& actors, const optim::SliderPriorSchedule* priors);

  const ExperimentConfig& config() const { return config_; }
  const cdpr::CdprModel& model() const { return model_; }
  double control_period_s() const { return config_.cdpr.simulation.control_period_s; }
  const ControllerDefinition& controller() const { return controller_; }

  // The declared actor `file` (ControllerNeeds::actors) as a controller block named `block_name`,
  // its actions split over the closed loop's commands as its agent's are
  // (cdpr::ActionOutputsOf). Throws std::logic_error for an undeclared file.
  std::unique_ptr<cdpr::PolicyBlock> MakePolicyBlock(const std::string& file, const std::string& block_name) const;
  const learning::ActorPolicy& actor(const std::string& file) const;

  // The Ipopt slider priors l_s*(x_d), every control period (needs ControllerNeeds::slider_priors,
  // std::logic_error otherwise): a systems::SequenceSource named "slider_prior" that plays back the
  // experiment's shared solve when there is one, else an optim::SliderPriorBlock solving online.
  // Both give the same simulation to the last bit; the shared solve's CPU time is charged to the run.
  std::unique_ptr<systems::System> MakeSliderPriors() const;
  // Sliders held at `positions_m` (a ConstantVectorSource named "fixed_sliders").
  std::unique_ptr<systems::System> MakeFixedSliders(const Eigen::Vector4d& positions_m = Eigen::Vector4d::Zero()) const;
  // The model-based tension block of pi0: computed torque on eq. (2) with the configuration's gains
  // and minimum-norm tensions (cdpr::ComputedTorqueController).
  std::unique_ptr<systems::System> MakeComputedTorque() const;
  // The same with integral action on the pose error (cdpr::IntegralComputedTorqueController, its
  // default integral gain): the model-based controller built for a robot unlike its model.
  std::unique_ptr<systems::System> MakeIntegralComputedTorque() const;

  // Whether MakeSliderPriors played back the shared solve (whose CPU time the run is charged).
  bool played_back_priors() const { return played_back_priors_; }

 private:
  const ExperimentConfig& config_;
  const ControllerDefinition& controller_;
  const TrainedActors& actors_;
  const optim::SliderPriorSchedule* priors_;
  cdpr::CdprModel model_;
  mutable bool played_back_priors_ = false;
};

}  // namespace rcdpr::experiments
