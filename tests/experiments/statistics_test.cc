#include "experiments/reporting/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rcdpr::experiments {
namespace {

// The t distribution's CDF at x by Simpson's rule on its density (independent of the quantiles).
double StudentCdf(double x, int v) {
  const double norm = std::exp(std::lgamma((v + 1) / 2.0) - std::lgamma(v / 2.0)) / std::sqrt(v * M_PI);
  const auto density = [&](double t) { return norm * std::pow(1.0 + t * t / v, -(v + 1) / 2.0); };
  const int intervals = 200000;
  const double h = x / intervals;
  double sum = density(0.0) + density(x);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * density(i * h);
  return 0.5 + sum * h / 3.0;
}

TEST(Statistics, TQuantilesHaveTheirProbability) {
  for (int v : {1, 2, 3, 4, 5, 9, 19, 29, 30, 31, 40, 99, 500}) {
    EXPECT_NEAR(StudentCdf(StudentT975(v), v), 0.975, 2e-6) << v << " degrees of freedom";
  }
  EXPECT_THROW(StudentT975(0), std::invalid_argument);
}

TEST(Statistics, MeanIntervalOfKnownSamples) {
  // 1, 2, 3, 4, 5: mean 3, SD sqrt(2.5), half-width t(4) sqrt(2.5) / sqrt(5).
  const MeanInterval five = CalcMeanInterval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(five.mean, 3.0);
  EXPECT_DOUBLE_EQ(five.sd, std::sqrt(2.5));
  EXPECT_NEAR(five.half_width, 2.77645 * std::sqrt(2.5 / 5.0), 1e-12);
  EXPECT_EQ(five.n, 5);
  const MeanInterval one = CalcMeanInterval({7.0});
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_EQ(one.half_width, 0.0);
  EXPECT_EQ(CalcMeanInterval({}).n, 0);
}

TEST(Statistics, EqualSamplesHaveNoSpread) {
  // pi0's value on three training seeds: (3 x) / 3 != x in the last bit for this x, which gave an
  // SD of about 1e-16 before the samples were shifted.
  const double x = 0.49543508709194095;
  const MeanInterval three = CalcMeanInterval({x, x, x});
  EXPECT_EQ(three.mean, x);
  EXPECT_EQ(three.sd, 0.0);
  EXPECT_EQ(three.half_width, 0.0);
  // A large offset costs no precision: 1e9 + (1, 2, 3).
  EXPECT_DOUBLE_EQ(CalcMeanInterval({1e9 + 1, 1e9 + 2, 1e9 + 3}).sd, 1.0);
}

}  // namespace
}  // namespace rcdpr::experiments
