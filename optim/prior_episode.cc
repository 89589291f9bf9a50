#include "optim/prior_episode.h"

#include <memory>

#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"

namespace rcdpr::optim {

void PrepareEpisode(const cdpr::ClosedLoop& loop, systems::Context* context, std::uint64_t seed,
                    const Eigen::Vector4d& initial_sliders_m) {
  loop.PrepareEpisode(context, seed, initial_sliders_m);
  if (const auto* prior = dynamic_cast<const SliderPriorBlock*>(loop.slider_block())) {
    prior->SetInitialSolution(&loop.diagram().GetMutableSubsystemContext(*prior, context), initial_sliders_m);
  }
}

Eigen::Vector4d SolveInitialPoint(const cdpr::ClosedLoop& loop, std::uint64_t seed, InitialPointOptimizer* optimizer) {
  auto context = loop.diagram().CreateDefaultContext();
  loop.PrepareEpisode(context.get(), seed, Eigen::Vector4d::Zero());
  const systems::Context& source = loop.diagram().GetSubsystemContext(loop.trajectory(), *context);
  return optimizer->Solve(loop.trajectory().GetTrajectory(source).Evaluate(0.0).pose).sliders_m;
}

systems::VectorLog RunComputedTorqueEpisode(const cdpr::CdprConfig& config, const PriorConfig& prior_config,
                                            bool priors, std::uint64_t seed) {
  const cdpr::CdprModel model(config.robot);
  const double period = config.simulation.control_period_s;
  cdpr::ControllerBlocks blocks;
  if (priors) {
    blocks.slider = std::make_unique<SliderPriorBlock>(model, prior_config, period);
  } else {
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  }
  blocks.tension = std::make_unique<cdpr::ComputedTorqueController>(model, config.controller, period);
  const cdpr::ClosedLoop loop(config, std::move(blocks));
  systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
  systems::Context& context = simulator.get_mutable_context();
  Eigen::Vector4d initial = Eigen::Vector4d::Zero();
  if (priors) {
    InitialPointOptimizer initial_point(model, prior_config);
    initial = SolveInitialPoint(loop, seed, &initial_point);
  }
  PrepareEpisode(loop, &context, seed, initial);
  simulator.AdvanceTo(loop.GetDuration(context));
  return loop.GetLog(context);
}

}  // namespace rcdpr::optim
