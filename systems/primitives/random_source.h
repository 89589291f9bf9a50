#pragma once

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Independent random samples held between sampling instants k * period: standard normal N(0, 1)
// (RandomGenerator::Normal) or uniform on [0, 1) (RandomGenerator::Uniform), entries in index
// order. Ports: output "output" (size n, no feedthrough). State: discrete group 0, the current
// sample; scratch 0, the RandomGenerator, seeded from the Context's random seed, so a seed
// reproduces the sequence exactly, with every compiler and standard library, and different seeds
// give different ones.
class RandomSource final : public LeafSystem {
 public:
  enum class Distribution { kGaussian, kUniform };

  RandomSource(Distribution distribution, int size, double sampling_period_s);

  void SetRandomState(Context* context) const override;

 private:
  void Draw(const Context& context, Eigen::Ref<Eigen::VectorXd> sample) const;
  void CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;

  Distribution distribution_;
};

}  // namespace rcdpr::systems
