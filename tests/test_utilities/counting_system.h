#pragma once

#include <atomic>

#include "systems/framework/leaf_system.h"

namespace rcdpr::test {

// A pass-through y = u + time that counts how often its output is computed, to observe caching.
// Ports: input "u" (size n), output "y" (size n; depends on the input and on time).
class CountingPassThrough final : public systems::LeafSystem {
 public:
  explicit CountingPassThrough(int size) : LeafSystem("counting") {
    DeclareVectorInputPort("u", size);
    DeclareVectorOutputPort(
        "y", size,
        [this](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          ++calls_;
          y = get_input_port(0).Eval(context).array() + context.get_time();
        },
        systems::Prerequisites::Input(0) | systems::Prerequisites::Time());
  }
  long calls() const { return calls_; }

 private:
  mutable std::atomic<long> calls_{0};
};

// dx/dt = a x (continuous state of size 1), output "x" (no feedthrough): the exponential.
class ExponentialGrowth final : public systems::LeafSystem {
 public:
  explicit ExponentialGrowth(double rate_per_s) : LeafSystem("exponential"), rate_per_s_(rate_per_s) {
    DeclareContinuousState(Eigen::VectorXd::Ones(1));
    DeclareVectorOutputPort(
        "x", 1,
        [](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_continuous_state(); },
        systems::Prerequisites::ContinuousState());
  }
  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    derivatives = rate_per_s_ * context.get_continuous_state();
  }

 private:
  double rate_per_s_;
};

}  // namespace rcdpr::test
