#include "systems/primitives/first_order_lag.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/analysis/simulator.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The step response against its closed form y = u + (y0 - u) exp(-t / tau), with CVODE (BDF, the
// default tolerances) and with RK4 at 1 ms (error O(h^4 / tau^4)).
TEST(FirstOrderLag, StepResponseIsTheExponential) {
  constexpr double kTau = 0.02;
  for (const IntegratorType type : {IntegratorType::kCvodeBdf, IntegratorType::kRungeKutta4}) {
    FirstOrderLag lag(kTau, Eigen::Vector2d(0.5, 2.0));
    IntegratorConfig integrator;
    integrator.type = type;
    integrator.fixed_step_s = 1e-3;
    Simulator simulator(lag, nullptr, integrator);
    lag.get_input_port(0).FixValue(&simulator.get_mutable_context(), Eigen::Vector2d(1.5, -1.0));
    for (const double t : {0.005, 0.02, 0.05, 0.1}) {
      simulator.AdvanceTo(t);
      const Eigen::VectorXd y = lag.get_output_port(0).Eval(simulator.get_context());
      const double decay = std::exp(-t / kTau);
      EXPECT_NEAR(y[0], 1.5 + (0.5 - 1.5) * decay, 1e-6) << "t = " << t;
      EXPECT_NEAR(y[1], -1.0 + (2.0 + 1.0) * decay, 3e-6) << "t = " << t;
    }
  }
}

TEST(FirstOrderLag, HasNoFeedthroughAndRejectsNonsense) {
  const FirstOrderLag lag(0.1, Eigen::Vector4d::Zero());
  EXPECT_FALSE(lag.HasDirectFeedthrough(0, 0));
  EXPECT_THAT([] { FirstOrderLag(0.0, Eigen::Vector4d::Zero()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the time constant must be a finite time > 0 s")));
}

}  // namespace
}  // namespace rcdpr::systems
