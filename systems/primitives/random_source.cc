#include "systems/primitives/random_source.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {

RandomSource::RandomSource(Distribution distribution, int size, double sampling_period_s)
    : LeafSystem("random_source"), distribution_(distribution) {
  if (size < 1) throw std::invalid_argument("RandomSource: size must be >= 1, got " + std::to_string(size));
  const int group = DeclareDiscreteState(size);
  DeclareAbstractState(std::mt19937_64());
  DeclareVectorOutputPort("output", size, &RandomSource::CalcOutput, Prerequisites::DiscreteState());
  // The sample for [0, period) is drawn by SetRandomState; updates draw the following ones.
  DeclarePeriodicDiscreteUpdate(sampling_period_s, sampling_period_s, group, &RandomSource::Draw);
}

void RandomSource::SetRandomState(Context* context) const {
  context->get_mutable_abstract_state<std::mt19937_64>(0).seed(context->get_random_seed());
  Draw(*context, context->get_mutable_discrete_state(0));
}

void RandomSource::Draw(const Context& context, Eigen::Ref<Eigen::VectorXd> sample) const {
  auto& engine = context.get_mutable_abstract_state<std::mt19937_64>(0);
  if (distribution_ == Distribution::kGaussian) {
    std::normal_distribution<double> normal;
    for (Eigen::Index i = 0; i < sample.size(); ++i) sample[i] = normal(engine);
  } else {
    std::uniform_real_distribution<double> uniform;
    for (Eigen::Index i = 0; i < sample.size(); ++i) sample[i] = uniform(engine);
  }
}

void RandomSource::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = context.get_discrete_state(0);
}

}  // namespace rcdpr::systems
