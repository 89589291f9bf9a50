#include "learning/environments/pendulum_env.h"

#include <algorithm>
#include <cmath>

#include "learning/common/random_generator.h"
#include "systems/math/constants.h"

namespace rcdpr::learning {
namespace {

using systems::kPi;

// Python's ((x + pi) % (2 pi)) - pi, whose % takes the sign of the divisor.
double NormalizeAngle(double x) {
  double r = std::fmod(x + kPi, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  return r - kPi;
}

}  // namespace

PendulumEnv::PendulumEnv()
    : Environment(3, Eigen::VectorXd::Constant(1, -kMaxTorqueNm), Eigen::VectorXd::Constant(1, kMaxTorqueNm)) {}

void PendulumEnv::SetState(double theta_rad, double theta_dot_rad_per_s) {
  theta_rad_ = theta_rad;
  theta_dot_rad_per_s_ = theta_dot_rad_per_s;
}

void PendulumEnv::DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) {
  RandomGenerator generator(seed);
  theta_rad_ = generator.Uniform(-kPi, kPi);
  theta_dot_rad_per_s_ = generator.Uniform(-1.0, 1.0);
  episode_step_ = 0;
  CalcObservation(observation);
}

void PendulumEnv::DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) {
  const double u = std::clamp(action[0], -kMaxTorqueNm, kMaxTorqueNm);
  const double angle = NormalizeAngle(theta_rad_);
  const double cost = angle * angle + 0.1 * theta_dot_rad_per_s_ * theta_dot_rad_per_s_ + 0.001 * u * u;
  const double acceleration =
      3.0 * kGravityMPerS2 / (2.0 * kLengthM) * std::sin(theta_rad_) + 3.0 / (kMassKg * kLengthM * kLengthM) * u;
  theta_dot_rad_per_s_ =
      std::clamp(theta_dot_rad_per_s_ + acceleration * kTimeStepS, -kMaxSpeedRadPerS, kMaxSpeedRadPerS);
  theta_rad_ += theta_dot_rad_per_s_ * kTimeStepS;
  ++episode_step_;
  CalcObservation(result->observation);
  result->reward = -cost;
  result->terminated = false;
  result->truncated = episode_step_ >= kMaxEpisodeSteps;
}

void PendulumEnv::CalcObservation(Eigen::Ref<Eigen::VectorXd> observation) const {
  observation << std::cos(theta_rad_), std::sin(theta_rad_), theta_dot_rad_per_s_;
}

}  // namespace rcdpr::learning
