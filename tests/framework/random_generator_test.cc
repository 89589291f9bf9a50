#include "systems/framework/random_generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Seeded with 0, the state starts with SplitMix64's first output 0xe220a8397b1dcdaf (the published
// reference value); the outputs below come from an independent transcription of xoshiro256**
// (Blackman and Vigna) and of the distributions as the header specifies them, in Python.
TEST(RandomGenerator, MatchesReferenceSequence) {
  RandomGenerator generator(0);
  EXPECT_EQ(generator.state()[0], 0xe220a8397b1dcdafULL);
  EXPECT_EQ(generator.NextU64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(generator.NextU64(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(generator.NextU64(), 0x1a5f849d4933e6e0ULL);
  RandomGenerator other(42);
  EXPECT_EQ(other.NextU64(), 1546998764402558742ULL);
  EXPECT_EQ(other.NextU64(), 6990951692964543102ULL);
  EXPECT_EQ(other.NextU64(), 12544586762248559009ULL);
}

// Uniform draws are exact arithmetic on the engine's bits, so they are pinned exactly.
TEST(RandomGenerator, UniformDrawsArePinned) {
  RandomGenerator unit(42);
  EXPECT_EQ(unit.Uniform(), 0.08386297105988216);
  EXPECT_EQ(unit.Uniform(), 0.3789802506626686);
  EXPECT_EQ(unit.Uniform(), 0.6800434110281394);
  RandomGenerator range(42);
  EXPECT_EQ(range.Uniform(-2.0, 3.0), -1.5806851447005892);
  EXPECT_EQ(range.Uniform(-2.0, 3.0), -0.10509874668665686);
  EXPECT_EQ(range.Uniform(-2.0, 3.0), 1.400217055140697);
}

// Normal draws go through std::log and std::cos, which a C library may round differently in the
// last bit: pinned to 4 ulp (EXPECT_DOUBLE_EQ).
TEST(RandomGenerator, NormalDrawsArePinnedAndTakeTwoUniformsEach) {
  RandomGenerator generator(42);
  EXPECT_DOUBLE_EQ(generator.Normal(), -0.303263064678738);
  EXPECT_DOUBLE_EQ(generator.Normal(), 1.3438117634372806);
  EXPECT_DOUBLE_EQ(generator.Normal(), 0.3834617912676943);
  EXPECT_DOUBLE_EQ(generator.Normal(), 0.9369624250258953);
  RandomGenerator uniforms(42);
  for (int i = 0; i < 8; ++i) uniforms.NextU64();
  EXPECT_EQ(generator.state(), uniforms.state());  // no cached partner sample
  // FillNormal uses both outputs of each pair, cosine then sine; an odd last entry is a Normal().
  float values[3];
  RandomGenerator fill(42);
  fill.FillNormal(values, 3);
  EXPECT_FLOAT_EQ(values[0], -0.303263064678738f);
  EXPECT_FLOAT_EQ(values[1], 0.28846173882942383f);
  EXPECT_FLOAT_EQ(values[2], 1.3438117634372806f);
  RandomGenerator four(42);
  for (int i = 0; i < 4; ++i) four.NextU64();
  EXPECT_EQ(fill.state(), four.state());
}

TEST(RandomGenerator, CopiesAndStatesResumeTheSequence) {
  RandomGenerator a(123);
  for (int i = 0; i < 10; ++i) a.Normal();
  RandomGenerator copy = a;
  RandomGenerator b(999);
  b.set_state(a.state());
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal();
    ASSERT_EQ(x, b.Normal());
    ASSERT_EQ(x, copy.Normal());
    const uint32_t k = a.UniformIndex(17);
    ASSERT_EQ(k, b.UniformIndex(17));
    ASSERT_EQ(k, copy.UniformIndex(17));
  }
  EXPECT_THAT([&] { b.set_state({0, 0, 0, 0}); }, ThrowsMessage<std::invalid_argument>(HasSubstr("all-zero state")));
}

TEST(RandomGenerator, DerivedSeedsArePinnedAndDiffer) {
  EXPECT_EQ(RandomGenerator::DeriveSeed(5, 7), 250939428576534645ULL);
  EXPECT_EQ(RandomGenerator::DeriveSeed(0, 1), 12277306271711888064ULL);
  EXPECT_NE(RandomGenerator::DeriveSeed(0, 1), RandomGenerator::DeriveSeed(0, 2));
  EXPECT_NE(RandomGenerator::DeriveSeed(0, 1), RandomGenerator::DeriveSeed(1, 1));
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
  for (int count : counts) EXPECT_NEAR(count, kSamples / 10.0, 700);
  EXPECT_THAT([&] { generator.UniformIndex(0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("n must be positive")));
}

}  // namespace
}  // namespace rcdpr::systems
