#pragma once

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// Zero-mean Gaussian measurement noise on the platform pose and velocity (Section III: "the output
// states of the system are perturbed with zero-mean Gaussian measurement noise"). A new sample is
// drawn every sampling period (the control period: the controllers read the measurement then) and
// held; a channel with sigma 0 passes its input through exactly. Ports: inputs "pose" (3),
// "velocity" (3); outputs "measured_pose" (3), "measured_velocity" (3), each the input plus
// sigma .* n. State: discrete group 0, the standard-normal sample n (6, drawn in channel order
// by RandomGenerator::Normal); scratch 0, the RandomGenerator, seeded from the Context's
// random seed.
class MeasurementNoise final : public systems::LeafSystem {
 public:
  // sigmas: [x m, y m, phi rad, x' m/s, y' m/s, phi' rad/s]
  MeasurementNoise(const Eigen::Matrix<double, 6, 1>& sigmas, double sampling_period_s);

  const Eigen::Matrix<double, 6, 1>& sigmas() const { return sigmas_; }
  void SetRandomState(systems::Context* context) const override;

 private:
  void Draw(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> sample) const;
  void CalcMeasured(const systems::Context& context, int channel, Eigen::Ref<Eigen::VectorXd> measured) const;

  Eigen::Matrix<double, 6, 1> sigmas_;
};

}  // namespace rcdpr::cdpr
