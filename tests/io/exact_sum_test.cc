#include "systems/math/exact_sum.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The property the evaluations need: a window's sum does not depend on what came before it.
TEST(ExactSum, AWindowsSumDoesNotDependOnTheHistoryBeforeIt) {
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> squared_error(0.0, 1e-4);
  std::vector<double> window(500);
  for (double& term : window) term = squared_error(generator);
  ExactSum fresh;
  for (double term : window) fresh.Add(term);
  ExactSum history;
  for (int i = 0; i < 100000; ++i) history.Add(squared_error(generator) * 1e3);
  ExactSum continued = history;
  for (double term : window) continued.Add(term);
  EXPECT_EQ((continued - history).value(), fresh.value());  // bit for bit
  // Plain doubles do not have it (the defect this class closes).
  double plain_history = 0.0;
  for (int i = 0; i < 1000; ++i) plain_history += 1e3 * squared_error(generator);
  double plain = plain_history;
  for (double term : window) plain += term;
  double plain_fresh = 0.0;
  for (double term : window) plain_fresh += term;
  EXPECT_NE(plain - plain_history, plain_fresh);
}

TEST(ExactSum, IsIndependentOfOrderAndAgreesWithALongDoubleSum) {
  std::mt19937_64 generator(5);
  std::uniform_real_distribution<double> term(-2.0, 2.0);
  std::vector<double> terms(2000);
  for (double& t : terms) t = term(generator) * std::pow(10.0, static_cast<int>(term(generator) * 3));
  ExactSum forward, backward, shuffled;
  long double reference = 0.0L;
  for (double t : terms) {
    forward.Add(t);
    reference += t;
  }
  for (auto t = terms.rbegin(); t != terms.rend(); ++t) backward.Add(*t);
  std::shuffle(terms.begin(), terms.end(), generator);
  for (double t : terms) shuffled.Add(t);
  EXPECT_EQ(forward.value(), backward.value());
  EXPECT_EQ(forward.value(), shuffled.value());
  EXPECT_NEAR(forward.value(), static_cast<double>(reference), 1e-12);
  ExactSum negative;
  negative.Add(-0.375);
  negative.Add(0.125);
  EXPECT_EQ(negative.value(), -0.25);
  ExactSum joined = forward;
  joined += negative;
  EXPECT_EQ((joined - negative).value(), forward.value());
}

TEST(ExactSum, RefusesTermsItCannotHoldExactly) {
  ExactSum sum;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e7, -1e7}) {
    EXPECT_THAT([&] { sum.Add(bad); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("ExactSum::Add: a term must be finite")));
  }
  sum.Add(8e6);
  EXPECT_EQ(sum.value(), 8e6);
}

}  // namespace
}  // namespace rcdpr::systems
