#include "learning/random_generator.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Seeded with 0, SplitMix64 gives 0xe220a8397b1dcdaf first (the published reference value); the
// outputs below come from an independent transcription of xoshiro256** (Blackman and Vigna).
TEST(RandomGenerator, MatchesReferenceSequence) {
  RandomGenerator generator(0);
  EXPECT_EQ(generator.state()[0], 0xe220a8397b1dcdafULL);
  EXPECT_EQ(generator.NextU64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(generator.NextU64(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(generator.NextU64(), 0x1a5f849d4933e6e0ULL);
}

TEST(RandomGenerator, StateRoundTripResumesTheSequence) {
  RandomGenerator a(123);
  for (int i = 0; i < 10; ++i) a.Normal();
  RandomGenerator b(999);
  b.set_state(a.state());
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(a.Normal(), b.Normal());
    ASSERT_EQ(a.UniformIndex(17), b.UniformIndex(17));
  }
  EXPECT_THAT([&] { b.set_state({0, 0, 0, 0}); }, ThrowsMessage<std::invalid_argument>(HasSubstr("all-zero state")));
}

TEST(RandomGenerator, DerivedSeedsDiffer) {
  EXPECT_NE(RandomGenerator::DeriveSeed(0, 1), RandomGenerator::DeriveSeed(0, 2));
  EXPECT_NE(RandomGenerator::DeriveSeed(0, 1), RandomGenerator::DeriveSeed(1, 1));
  EXPECT_EQ(RandomGenerator::DeriveSeed(5, 7), RandomGenerator::DeriveSeed(5, 7));
}

TEST(RandomGenerator, DistributionsHaveTheirMoments) {
  RandomGenerator generator(7);
  constexpr int kSamples = 200000;
  double sum = 0.0, sum_squares = 0.0, uniform_sum = 0.0;
  std::vector<int> counts(10, 0);
  for (int i = 0; i < kSamples; ++i) {
    const double x = generator.Normal();
    sum += x;
    sum_squares += x * x;
    const double u = generator.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    uniform_sum += u;
    const uint32_t k = generator.UniformIndex(10);
    ASSERT_LT(k, 10u);
    ++counts[k];
  }
  // Standard errors: mean 1/sqrt(n) = 0.0022, variance sqrt(2/n) = 0.0032; bounds are ~5 sigma.
  EXPECT_NEAR(sum / kSamples, 0.0, 0.012);
  EXPECT_NEAR(sum_squares / kSamples, 1.0, 0.016);
  EXPECT_NEAR(uniform_sum / kSamples, 0.5, 0.004);
  for (int count : counts) EXPECT_NEAR(count, kSamples / 10, 700);
  EXPECT_THAT([&] { generator.UniformIndex(0); }, ThrowsMessage<std::invalid_argument>(HasSubstr("n must be positive")));
}

}  // namespace
}  // namespace rcdpr::learning
