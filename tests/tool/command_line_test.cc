#include "examples/rcdpr/command_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::tool {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

CommandLine Make() {
  return CommandLine("demo", "A demo.",
                     {{"out", "DIR", "output", "", true},
                      {"seed", "N", "seed", "0"},
                      {"pose", "x,y,phi", "pose", ""},
                      {"quiet", "", "no output", ""}});
}

TEST(CommandLine, ParsesValuesSwitchesAndDefaults) {
  CommandLine line = Make();
  ASSERT_TRUE(line.Parse({"--out", "/tmp/a", "--pose=0.1,0.2,0", "--quiet"}));
  EXPECT_EQ(line.Get("out"), "/tmp/a");
  EXPECT_EQ(line.GetInt("seed"), 0);
  EXPECT_TRUE(line.GetSwitch("quiet"));
  EXPECT_EQ(line.GetDoubles("pose", 3), (std::vector<double>{0.1, 0.2, 0.0}));
  EXPECT_FALSE(Make().Parse({"--help"}));
  EXPECT_THAT(Make().Usage(), HasSubstr("usage: rcdpr demo --out DIR [--seed N]"));
}

TEST(CommandLine, ReportsUsageErrors) {
  EXPECT_THAT([] { Make().Parse({"--out", "x", "--speed", "3"}); },
              ThrowsMessage<UsageError>(HasSubstr("rcdpr demo: unknown flag '--speed'")));
  EXPECT_THAT([] { Make().Parse({"--seed", "3"}); },
              ThrowsMessage<UsageError>(HasSubstr("missing required flag '--out DIR'")));
  EXPECT_THAT([] { Make().Parse({"--out"}); }, ThrowsMessage<UsageError>(HasSubstr("'--out' needs a value (DIR)")));
  EXPECT_THAT([] { Make().Parse({"--out", "x", "--quiet=yes"}); },
              ThrowsMessage<UsageError>(HasSubstr("'--quiet' is a switch and takes no value")));
  CommandLine line = Make();
  line.Parse({"--out", "x", "--seed", "3.5", "--pose", "1,2"});
  EXPECT_THAT([&] { line.GetInt("seed"); }, ThrowsMessage<UsageError>(HasSubstr("expects an integer, got '3.5'")));
  EXPECT_THAT([&] { line.GetDoubles("pose", 3); }, ThrowsMessage<UsageError>(HasSubstr("expects 3 comma-separated")));
}

}  // namespace
}  // namespace rcdpr::tool
