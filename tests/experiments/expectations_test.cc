#include "experiments/commands/expectations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiments/commands/command_line.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::vector<std::string> kNames = {"rmse_mm", "feasible_share"};

TEST(Expectations, ParseAndCheckEachComparison) {
  const auto expectations = ParseExpectations("rmse_mm<0.5, feasible_share>=1,rmse_mm > 0.1,rmse_mm<=0.2", kNames);
  ASSERT_EQ(expectations.size(), 4u);
  EXPECT_EQ(expectations[1].comparison, ">=");
  const auto results = CheckExpectations(expectations, {{"rmse_mm", 0.2}, {"feasible_share", 1.0}});
  EXPECT_TRUE(results[0].passed);
  EXPECT_TRUE(results[1].passed);
  EXPECT_TRUE(results[2].passed);
  EXPECT_TRUE(results[3].passed);
  const auto failed = CheckExpectations(ParseExpectations("rmse_mm<0.1", kNames), {{"rmse_mm", 0.2}});
  EXPECT_FALSE(failed[0].passed);
  EXPECT_EQ(failed[0].Describe(), "rmse_mm < 0.1: 0.2 (FAILED)");
}

TEST(Expectations, RejectMalformedBoundsAndUnknownMetrics) {
  EXPECT_THAT([] { ParseExpectations("rmse<1", kNames); },
              ThrowsMessage<UsageError>(HasSubstr("unknown metric 'rmse' (known: rmse_mm, feasible_share)")));
  EXPECT_THAT([] { ParseExpectations("rmse_mm=1", kNames); },
              ThrowsMessage<UsageError>(HasSubstr("has no comparison")));
  EXPECT_THAT([] { ParseExpectations("rmse_mm<abc", kNames); },
              ThrowsMessage<UsageError>(HasSubstr("needs a number after '<'")));
}

}  // namespace
}  // namespace rcdpr::experiments
