#include "experiments/controllers/shared_reference.h"

namespace rcdpr::experiments {

SharedReference::SharedReference(const ExperimentConfig& config, const cdpr::ClosedLoop& probe, std::uint64_t seed,
                                 optim::InitialPointOptimizer* initial_point)
    : config_(config), seed_(seed), initial_point_(initial_point) {
  auto context = probe.diagram().CreateDefaultContext();
  probe.PrepareEpisode(context.get(), seed, Eigen::Vector4d::Zero());
  reference_ = probe.trajectory().GetTrajectory(probe.diagram().GetSubsystemContext(probe.trajectory(), *context));
  duration_s_ = probe.GetDuration(*context);
}

const Eigen::Vector4d& SharedReference::InitialSliders() {
  if (!initial_sliders_) initial_sliders_ = initial_point_->Solve(reference_->Evaluate(0.0).pose).sliders_m;
  return *initial_sliders_;
}

const optim::SliderPriorSchedule& SharedReference::Priors() {
  if (!priors_) {
    priors_ =
        optim::ComputeSliderPriorSchedule(cdpr::CdprModel(config_.cdpr.robot), config_.prior, *reference_,
                                          config_.cdpr.simulation.control_period_s, duration_s_, InitialSliders());
  }
  return *priors_;
}

cdpr::ClosedLoop MakeReferenceProbe(const ExperimentConfig& config) {
  cdpr::ClosedLoopOptions options;
  options.log = false;
  return cdpr::ClosedLoop(config.cdpr, cdpr::ControllerBlocks{}, options);
}

}  // namespace rcdpr::experiments
