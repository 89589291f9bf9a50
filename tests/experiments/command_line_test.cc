#include "experiments/commands/command_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

CommandLine Make() {
  return CommandLine("rcdpr demo", "A demo.",
                     {{"out", "DIR", "output", "", true},
                      {"seed", "N", "seed", "0"},
                      {"pose", "x,y,phi", "pose", ""},
                      {"quiet", "", "no output", ""}});
}

TEST(CommandLine, ParsesValuesSwitchesAndDefaults) {
  CommandLine line = Make();
  ASSERT_TRUE(line.Parse({"--out", "/tmp/a", "--pose=0.1,0.2,0", "--quiet"}));
  EXPECT_EQ(line.Get("out"), "/tmp/a");
  EXPECT_EQ(line.GetInt("seed", 0, 10), 0);
  EXPECT_EQ(line.GetUnsigned("seed"), 0u);
  EXPECT_TRUE(line.GetSwitch("quiet"));
  EXPECT_EQ(line.GetDoubles("pose", 3), (std::vector<double>{0.1, 0.2, 0.0}));
  EXPECT_FALSE(Make().Parse({"--help"}));
  EXPECT_THAT(Make().Usage(), HasSubstr("usage: rcdpr demo --out DIR [--seed N]"));
}

TEST(CommandLine, ReportsUsageErrors) {
  EXPECT_THAT(
      [] {
        Make().Parse({"--out", "x", "--speed", "3"});
      },
      ThrowsMessage<UsageError>(HasSubstr("rcdpr demo: unknown flag '--speed'")));
  EXPECT_THAT(
      [] {
        Make().Parse({"--seed", "3"});
      },
      ThrowsMessage<UsageError>(HasSubstr("missing required flag '--out DIR'")));
  EXPECT_THAT([] { Make().Parse({"--out"}); }, ThrowsMessage<UsageError>(HasSubstr("'--out' needs a value (DIR)")));
  EXPECT_THAT(
      [] {
        Make().Parse({"--out", "x", "--quiet=yes"});
      },
      ThrowsMessage<UsageError>(HasSubstr("'--quiet' is a switch and takes no value")));
  CommandLine line = Make();
  line.Parse({"--out", "x", "--seed", "3.5", "--pose", "1,2"});
  EXPECT_THAT([&] { line.GetInt("seed", 0, 10); },
              ThrowsMessage<UsageError>(HasSubstr("'--seed' expects an integer in [0, 10], got '3.5'")));
  EXPECT_THAT([&] { line.GetDoubles("pose", 3); }, ThrowsMessage<UsageError>(HasSubstr("expects 3 comma-separated")));
}

// Integers are read into their own type with their range checked: no wrap-around, no narrowing.
TEST(CommandLine, ChecksTheRangeOfIntegers) {
  auto value = [](const std::string& text) {
    CommandLine line = Make();
    line.Parse({"--out", "x", "--seed", text});
    return line;
  };
  EXPECT_EQ(value("7").GetInt("seed", 1, 2147483647), 7);
  EXPECT_EQ(value("+7").GetInt("seed", 1, 10), 7);
  EXPECT_EQ(value("-3").GetInt("seed", -5, 10), -3);
  for (const std::string text : {"4294967297", "2147483648", "0", "1e3", " 7", "7 ", "", "0x10", "--1"}) {
    EXPECT_THAT(
        [&] { value(text).GetInt("seed", 1, 2147483647); },
        ThrowsMessage<UsageError>(HasSubstr("'--seed' expects an integer in [1, 2147483647], got '" + text + "'")))
        << text;
  }
  EXPECT_EQ(value("18446744073709551615").GetUnsigned("seed"), 18446744073709551615ULL);
  for (const std::string text : {"-1", "18446744073709551616", "+-1", "1.0"}) {
    EXPECT_THAT([&] { value(text).GetUnsigned("seed"); },
                ThrowsMessage<UsageError>(
                    HasSubstr("'--seed' expects an integer in [0, 18446744073709551615], got '" + text + "'")))
        << text;
  }
  EXPECT_THAT([&] { value("11").GetUnsigned("seed", 10); },
              ThrowsMessage<UsageError>(HasSubstr("expects an integer in [0, 10], got '11'")));
}

TEST(CommandLine, SplitsListsOfNames) {
  auto list = [](const std::string& text) {
    CommandLine line = Make();
    line.Parse({"--out", text});
    return line.GetList("out");
  };
  EXPECT_EQ(list("pi0,my_pd"), (std::vector<std::string>{"pi0", "my_pd"}));
  for (const std::string text : {"pi0,,pi1", "pi0,", ",pi0"}) {
    EXPECT_THAT([&] { list(text); }, ThrowsMessage<UsageError>(HasSubstr("expects a comma-separated list of names")))
        << text;
  }
}

TEST(CommandLine, CollectsOperandsWhereTheCommandTakesThem) {
  auto make = [] {
    return CommandLine("rcdpr view", "Views logs.", {{"out", "FILE", "output", "", true}},
                       {"LOG.csv", "closed-loop logs", 1});
  };
  CommandLine line = make();
  ASSERT_TRUE(line.Parse({"a.csv", "--out", "v.html", "b.csv"}));
  EXPECT_EQ(line.operands(), (std::vector<std::string>{"a.csv", "b.csv"}));
  EXPECT_EQ(line.Get("out"), "v.html");
  EXPECT_THAT(make().Usage(), HasSubstr("usage: rcdpr view LOG.csv [LOG.csv ...] --out FILE"));
  EXPECT_THAT(make().Usage(), HasSubstr("operands:\n  LOG.csv ...                  closed-loop logs\n\nflags:"));
  EXPECT_THAT(
      [&] {
        make().Parse({"--out", "v.html"});
      },
      ThrowsMessage<UsageError>(HasSubstr("rcdpr view: needs at least 1 LOG.csv (got 0)")));
  EXPECT_THAT(
      [] {
        Make().Parse({"--out", "x", "a.csv"});
      },
      ThrowsMessage<UsageError>(HasSubstr("rcdpr demo: unexpected argument 'a.csv'")));
}

}  // namespace
}  // namespace rcdpr::experiments
