#include "learning/networks/adam.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// lr 0.1, beta1 0.9, beta2 0.999, eps 1e-8, p0 = (1, -2), g1 = (0.5, -1), g2 = (0.1, 0.3).
// Step 1: m = 0.1 g1 = (0.05, -0.1), v = 0.001 g1^2 = (2.5e-4, 1e-3); the bias corrections 0.1
//   and 0.001 cancel them to g1 and g1^2, so p1 = p0 - 0.1 g1 / |g1| = (0.9, -1.9) (up to eps).
// Step 2: m = 0.9 m + 0.1 g2 = (0.055, -0.06), v = 0.999 v + 0.001 g2^2 = (2.5975e-4, 1.089e-3),
//   lr / (1 - 0.9^2) = 0.1 / 0.19, sqrt(1 - 0.999^2) = sqrt(1.999e-3):
//   p2 = p1 - (0.1 / 0.19) m / (sqrt(v) / sqrt(1.999e-3) + eps) = (0.8196959, -1.8572151).
TEST(Adam, TwoStepsMatchHandComputation) {
  Adam adam(2, {0.1, 0.9, 0.999, 1e-8});
  Eigen::VectorXf p(2);
  p << 1.0f, -2.0f;
  Eigen::VectorXf g(2);
  g << 0.5f, -1.0f;
  adam.Step(p, g);
  EXPECT_NEAR(p[0], 0.9f, 1e-6f);
  EXPECT_NEAR(p[1], -1.9f, 1e-6f);
  // Float arithmetic: relative errors of a few 1e-7.
  EXPECT_NEAR(adam.first_moment()[0], 0.05f, 1e-7f * 0.05f);
  EXPECT_NEAR(adam.second_moment()[1], 1e-3f, 1e-6f * 1e-3f);
  g << 0.1f, 0.3f;
  adam.Step(p, g);
  EXPECT_NEAR(p[0], 0.8196959f, 2e-6f);
  EXPECT_NEAR(p[1], -1.8572151f, 2e-6f);
  EXPECT_NEAR(adam.first_moment()[0], 0.055f, 1e-6f * 0.055f);
  EXPECT_NEAR(adam.first_moment()[1], -0.06f, 1e-6f * 0.06f);
  EXPECT_NEAR(adam.second_moment()[0], 2.5975e-4f, 1e-6f * 2.5975e-4f);
  EXPECT_NEAR(adam.second_moment()[1], 1.089e-3f, 1e-6f * 1.089e-3f);
  EXPECT_EQ(adam.step_count(), 2);
}

TEST(Adam, RestoredStateContinuesIdentically) {
  Adam a(3, {});
  Eigen::VectorXf pa = Eigen::VectorXf::LinSpaced(3, -1.0f, 1.0f);
  const Eigen::VectorXf g = Eigen::VectorXf::LinSpaced(3, 0.3f, -0.2f);
  a.Step(pa, g);
  Adam b(3, {});
  b.SetState(a.first_moment(), a.second_moment(), a.step_count());
  Eigen::VectorXf pb = pa;
  a.Step(pa, g);
  b.Step(pb, g);
  EXPECT_EQ(pa, pb);
}

TEST(Adam, RejectsBadArguments) {
  EXPECT_THAT([] { Adam(0, {}); }, ThrowsMessage<std::invalid_argument>(HasSubstr("must be positive (got 0)")));
  EXPECT_THAT([] { Adam(2, {0.1, 1.0, 0.999, 1e-8}); }, ThrowsMessage<std::invalid_argument>(HasSubstr("beta1 1")));
  Adam adam(2, {});
  Eigen::VectorXf p(3), g(2);
  EXPECT_THAT([&] { adam.Step(p, g); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("must have 2 entries (got 3 and 2)")));
  EXPECT_THAT([&] { adam.SetState(g, g, -1); }, ThrowsMessage<std::invalid_argument>(HasSubstr("step count -1")));
}

}  // namespace
}  // namespace rcdpr::learning
