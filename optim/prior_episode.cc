#include "optim/prior_episode.h"

namespace rcdpr::optim {

void PrepareEpisode(const cdpr::ClosedLoop& loop, systems::Context* context, std::uint64_t seed,
                    const Eigen::Vector4d& initial_sliders_m) {
  loop.PrepareEpisode(context, seed, initial_sliders_m);
  if (const auto* prior = dynamic_cast<const SliderPriorBlock*>(loop.slider_block())) {
    prior->SetInitialSolution(&loop.diagram().GetMutableSubsystemContext(*prior, context), initial_sliders_m);
  }
}

Eigen::Vector4d SolveInitialPoint(const cdpr::ClosedLoop& loop, std::uint64_t seed,
                                  InitialPointOptimizer* optimizer) {
  auto context = loop.diagram().CreateDefaultContext();
  loop.PrepareEpisode(context.get(), seed, Eigen::Vector4d::Zero());
  const systems::Context& source = loop.diagram().GetSubsystemContext(loop.trajectory(), *context);
  return optimizer->Solve(loop.trajectory().GetTrajectory(source).Evaluate(0.0).pose).sliders_m;
}

}  // namespace rcdpr::optim
