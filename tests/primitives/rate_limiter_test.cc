#include "systems/primitives/rate_limiter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "systems/analysis/simulator.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A step from 0 to (1, -0.25) at rate 20 /s, sampled every 10 ms: a ramp of 0.2 per sample up to
// the input, element by element, then held: y in period k is min(u, (k + 1) r T).
TEST(RateLimiter, TurnsAStepIntoARampOfItsRate) {
  RateLimiter limiter(0.01, 20.0, Eigen::Vector2d::Zero());
  Simulator simulator(limiter);
  limiter.get_input_port(0).FixValue(&simulator.get_mutable_context(), Eigen::Vector2d(1.0, -0.25));
  for (int k = 0; k < 8; ++k) {
    simulator.AdvanceTo((k + 0.5) * 0.01);
    const Eigen::VectorXd y = limiter.get_output_port(0).Eval(simulator.get_context());
    EXPECT_NEAR(y[0], std::min(1.0, (k + 1) * 0.2), 1e-15) << k;
    EXPECT_NEAR(y[1], std::max(-0.25, -(k + 1) * 0.2), 1e-15) << k;
  }
  EXPECT_FALSE(limiter.HasDirectFeedthrough(0, 0));
  EXPECT_THAT([] { RateLimiter(0.01, 0.0, Eigen::Vector2d::Zero()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the rate must be finite and > 0 per second")));
}

}  // namespace
}  // namespace rcdpr::systems
