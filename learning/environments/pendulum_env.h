#pragma once

#include <cstdint>

#include "learning/environments/environment.h"

namespace rcdpr::learning {

// Gym's Pendulum-v1 (classic_control/pendulum.py), the standard TD3 known-answer benchmark: swing a
// pendulum up and hold it upright with a torque u in [-2, 2] N m.
//   g = 10 m/s^2, m = 1 kg, l = 1 m, dt = 0.05 s, |theta_dot| <= 8 rad/s;
//   semi-implicit Euler: theta_dot' = clip(theta_dot + (3 g / (2 l) sin(theta) + 3 / (m l^2) u) dt, +-8),
//                        theta' = theta + theta_dot' dt;
//   reward = -(normalize(theta)^2 + 0.1 theta_dot^2 + 0.001 u^2) for the state before the step,
//   normalize(x) = ((x + pi) mod 2 pi) - pi; theta = 0 is upright.
// Observation [cos(theta), sin(theta), theta_dot]; Reset draws theta uniform in [-pi, pi] and
// theta_dot uniform in [-1, 1] from the seed. Never terminates; truncated after 200 steps (Gym's
// TimeLimit). Actions outside the bounds are clipped, as in Gym.
class PendulumEnv final : public Environment {
 public:
  static constexpr double kMaxTorqueNm = 2.0;
  static constexpr double kMaxSpeedRadPerS = 8.0;
  static constexpr double kTimeStepS = 0.05;
  static constexpr double kGravityMPerS2 = 10.0;
  static constexpr double kMassKg = 1.0;
  static constexpr double kLengthM = 1.0;
  static constexpr int kMaxEpisodeSteps = 200;

  PendulumEnv();

  double theta_rad() const { return theta_rad_; }
  double theta_dot_rad_per_s() const { return theta_dot_rad_per_s_; }
  int episode_step() const { return episode_step_; }
  // Sets the state directly (for tests); the episode step counter is left unchanged.
  void SetState(double theta_rad, double theta_dot_rad_per_s);

 private:
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override;
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) override;
  void CalcObservation(Eigen::Ref<Eigen::VectorXd> observation) const;

  double theta_rad_ = 0.0;
  double theta_dot_rad_per_s_ = 0.0;
  int episode_step_ = 0;
};

}  // namespace rcdpr::learning
