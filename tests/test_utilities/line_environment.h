#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "learning/environments/environment.h"

namespace rcdpr::test {

// A one-dimensional test MDP: x' = x + a, reward -x^2 (or a poisoned value), terminated when
// |x| > 5, truncated after `length` steps; records the reset seeds. Observation [x, step].
class LineEnv final : public learning::Environment {
 public:
  explicit LineEnv(int length)
      : Environment(2, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)), length_(length) {}

  std::vector<uint64_t> seeds;
  int poison_step = -1;  // global step whose reward (or observation) is poisoned
  bool poison_observation = false;
  double poison_value = std::numeric_limits<double>::quiet_NaN();
  double drift = 0.0;  // added to x each step

 private:
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override {
    seeds.push_back(seed);
    x_ = 0.0;
    step_ = 0;
    observation << x_, 0.0;
  }
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, learning::StepResult* result) override {
    x_ += action[0] + drift;
    ++step_;
    ++global_step_;
    result->observation << x_, static_cast<double>(step_);
    result->reward = -x_ * x_;
    if (global_step_ == poison_step) {
      if (poison_observation)
        result->observation[1] = poison_value;
      else
        result->reward = poison_value;
    }
    result->terminated = std::abs(x_) > 5.0;
    result->truncated = step_ >= length_;
  }

  int length_;
  double x_ = 0.0;
  int step_ = 0;
  int global_step_ = 0;
};

}  // namespace rcdpr::test
