#include "systems/primitives/random_source.h"

#include <stdexcept>
#include <string>

#include "systems/framework/random_generator.h"

namespace rcdpr::systems {

RandomSource::RandomSource(Distribution distribution, int size, double sampling_period_s)
    : LeafSystem("random_source"), distribution_(distribution) {
  if (size < 1) throw std::invalid_argument("RandomSource: size must be >= 1, got " + std::to_string(size));
  const int group = DeclareDiscreteState(size);
  DeclareScratch(RandomGenerator());
  DeclareVectorOutputPort("output", size, &RandomSource::CalcOutput, Prerequisites::DiscreteState());
  // The sample for [0, period) is drawn by SetRandomState; updates draw the following ones.
  DeclarePeriodicDiscreteUpdate(sampling_period_s, sampling_period_s, group, &RandomSource::Draw);
}

void RandomSource::SetRandomState(Context* context) const {
  context->get_mutable_scratch<RandomGenerator>(0) = RandomGenerator(context->get_random_seed());
  Draw(*context, context->get_mutable_discrete_state(0));
}

void RandomSource::Draw(const Context& context, Eigen::Ref<Eigen::VectorXd> sample) const {
  auto& generator = context.get_mutable_scratch<RandomGenerator>(0);
  for (Eigen::Index i = 0; i < sample.size(); ++i) {
    sample[i] = distribution_ == Distribution::kGaussian ? generator.Normal() : generator.Uniform();
  }
}

void RandomSource::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = context.get_discrete_state(0);
}

}  // namespace rcdpr::systems
