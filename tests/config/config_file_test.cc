#include "systems/config/config_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The ConfigError message for parsing `text` (named "c.yaml") and reading int field `key` of
// section "s" in [min, max]; "no error" if there is none.
std::string ErrorOf(const std::string& text, const std::string& key = "", int min = 0, int max = 0) {
  try {
    const ConfigFile file = ConfigFile::Parse(text, "c.yaml");
    if (!key.empty()) file.Section("s").GetInt(key, min, max);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigFile, DuplicateFieldsNameThePathAndBothLines) {
  EXPECT_EQ(ErrorOf("robot:\n  mass_kg: 0.1\n  frame_side_m: 0.86\n  mass_kg: 5.0\n"),
            "c.yaml:4: duplicate field 'robot.mass_kg' (first at line 2, again at line 4)");
  EXPECT_EQ(ErrorOf("robot:\n  mass_kg: 0.1\nnoise: {}\nrobot:\n  mass_kg: 5.0\n"),
            "c.yaml:4: duplicate section 'robot' (first at line 1, again at line 4)");
  const std::string nested = "learning:\n  agents:\n    tau:\n      td3: {discount: 0.9,\n            discount: 0.5}\n";
  EXPECT_EQ(ErrorOf(nested),
            "c.yaml:5: duplicate field 'learning.agents.tau.td3.discount' (first at line 4, again at line 5)");
  EXPECT_EQ(ErrorOf("robot:\n  cables:\n    - {a: 1}\n    - {a: 2,\n       a: 3}\n"),
            "c.yaml:5: duplicate field 'robot.cables[1].a' (first at line 4, again at line 5)");
  // The same key in different mappings, and the same value twice, are fine.
  EXPECT_EQ(ErrorOf("a: {x: 1, y: 1}\nb: {x: 1, l: [{x: 2}, {x: 3}]}\n"), "no error");
}

TEST(ConfigFile, RejectsASecondDocumentAndKeysThatAreNotNames) {
  EXPECT_EQ(ErrorOf("robot: {mass_kg: 0.1}\n---\nrobot: {mass_kg: 5.0}\n"),
            "c.yaml:2: a second YAML document ('---'); a configuration file is one document");
  EXPECT_EQ(ErrorOf("robot:\n  ? [1, 2]\n  : 3\n"), "c.yaml:2: expected a plain name as a key in 'robot', got a list");
  EXPECT_EQ(ErrorOf("a: &x 1\nb:\n  *x : 2\n"), "c.yaml:3: expected a plain name as a key in 'b', got an alias");
  EXPECT_EQ(ErrorOf("? {a: 1}\n: 2\n"), "c.yaml:1: expected a plain name as a key, got a mapping");
  EXPECT_EQ(ErrorOf("s:\n  : 2\n"), "c.yaml:2: expected a plain name as a key in 's', got an empty key");
  EXPECT_THAT(ErrorOf("s: [1, 2"), HasSubstr("c.yaml:1: invalid YAML"));
}

// yaml-cpp's depth limit said only "bad file".
TEST(ConfigFile, NamesNestingTooDeepForTheReader) {
  EXPECT_THAT(ErrorOf("s: " + std::string(3000, '[') + std::string(3000, ']')),
              ::testing::MatchesRegex("c.yaml:1: invalid YAML: nested [0-9]+ levels deep, deeper than the YAML reader "
                                      "follows .*"));
}

// A reader may fail at an optional field that is absent (its value is implied by another): the
// error names the field at its mapping's line, and says it was not given.
TEST(ConfigFile, FailingAtAnAbsentFieldNamesItAtItsMapping) {
  const ConfigFile file = ConfigFile::Parse("a: 1\ns:\n  present: 2\n", "c.yaml");
  const ConfigNode section = file.Section("s");
  EXPECT_THAT(
      [&] { section.Fail("absent", "a time constant > 0 s"); },
      ThrowsMessage<ConfigError>(HasSubstr("c.yaml:3: field 's.absent': expected a time constant > 0 s, got nothing")));
}

TEST(ConfigFile, IntegersAreDecimalAndInRange) {
  for (const char* text : {"4294967297", "2147483649", "-2147483649", "99999999999999999999", "1e3", "3.5", "-0", "007",
                           "+5", "0x10", "1_000", "five", "''", "[1]", "{a: 1}", "101", "-1"}) {
    EXPECT_THAT(ErrorOf(std::string("s:\n  n: ") + text + "\n", "n", 0, 100),
                HasSubstr("c.yaml:2: field 's.n': expected an integer in [0, 100], got "))
        << text;
  }
  EXPECT_THAT(ErrorOf("s:\n  n: 4294967297\n", "n", 0, 100), HasSubstr("got '4294967297'"));
  EXPECT_THAT(ErrorOf("s:\n  n: [1]\n", "n", 0, 100), HasSubstr("got a list"));
  EXPECT_THAT(ErrorOf("s: {}\n", "n", 2, 9), HasSubstr("missing field 's.n' (an integer in [2, 9])"));
  const ConfigFile file = ConfigFile::Parse("s: {a: 0, b: -7, c: 100, d: 2147483647, e: -2147483648, f: '42'}\n", "c");
  const ConfigNode node = file.Section("s");
  EXPECT_EQ(node.GetInt("a", 0, 100), 0);
  EXPECT_EQ(node.GetInt("b", -10, 10), -7);
  EXPECT_EQ(node.GetInt("c", 0, 100), 100);
  EXPECT_EQ(node.GetInt("d"), 2147483647);
  EXPECT_EQ(node.GetInt("e"), -2147483647 - 1);
  EXPECT_EQ(node.GetInt("f", 0, 100), 42);
}

class ConfigFileLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() / ("rcdpr_config_file_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path directory_;
};

TEST_F(ConfigFileLoad, NamesThePathAndWhyItCannotBeRead) {
  EXPECT_THAT([&] { ConfigFile::Load(directory_.string()); },
              ThrowsMessage<ConfigError>(
                  HasSubstr(directory_.string() + ": cannot read the configuration file: it is a directory")));
  EXPECT_THAT([] { ConfigFile::Load("/nonexistent/robot.yaml"); },
              ThrowsMessage<ConfigError>(HasSubstr(
                  "/nonexistent/robot.yaml: cannot open the configuration file (No such file or directory)")));
  // Opens, but every read fails (also for root, who may open anything).
  EXPECT_THAT(
      [] { ConfigFile::Load("/proc/self/mem"); },
      ThrowsMessage<ConfigError>(HasSubstr("/proc/self/mem: cannot read the configuration file (Input/output error)")));
  const std::string large = (directory_ / "large.yaml").string();
  std::ofstream(large) << "a: '" << std::string(1 << 20, 'x') << "'\n";
  EXPECT_THAT(
      [&] { ConfigFile::Load(large); },
      ThrowsMessage<ConfigError>(HasSubstr(large + ": cannot read the configuration file: it is larger than 1 MiB")));
  const std::string duplicate = (directory_ / "duplicate.yaml").string();
  std::ofstream(duplicate) << "robot:\n  mass_kg: 0.1\n  mass_kg: 5.0\n";
  EXPECT_THAT([&] { ConfigFile::Load(duplicate); },
              ThrowsMessage<ConfigError>(
                  HasSubstr(duplicate + ":3: duplicate field 'robot.mass_kg' (first at line 2, again at line 3)")));
  const std::string good = (directory_ / "good.yaml").string();
  std::ofstream(good) << "s: {n: 3}\n";
  EXPECT_EQ(ConfigFile::Load(good).Section("s").GetInt("n", 0, 5), 3);
}

}  // namespace
}  // namespace rcdpr::systems
