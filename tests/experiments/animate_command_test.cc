#include "experiments/commands/animate_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/commands/experiment_main.h"
#include "experiments/controllers/built_in_controllers.h"
#include "experiments/reporting/closed_loop_log.h"
#include "tests/test_utilities/synthetic_closed_loop_log.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;

int RunAnimate(std::vector<std::string> arguments) {
  static const ControllerRegistry registry = BuiltInControllers();
  arguments.insert(arguments.begin(), {"rcdpr", "animate"});
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return RunSubcommands(static_cast<int>(argv.size()), argv.data(), ExperimentSubcommands(registry));
}

std::string PagesFolder(const std::string& name) {
  const std::filesystem::path folder = ::testing::TempDir() + "animate_command_" + name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

std::string ReadPage(const std::string& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

TEST(AnimateCommand, LabelsLogsByTheirController) {
  EXPECT_EQ(LabelOfLog("out/compare/trajectory_pi3.csv"), "pi3");
  EXPECT_EQ(LabelOfLog("out/pi2/log.csv"), "pi2");
  EXPECT_EQ(LabelOfLog("log.csv"), "log");
  EXPECT_EQ(LabelOfLog("runs/my run.csv"), "my run");
  EXPECT_EQ(LabelOfLog("trajectory_.csv"), "trajectory_");
}

TEST(AnimateCommand, WritesOnePageOfEveryLog) {
  const std::string folder = PagesFolder("pages");
  WriteClosedLoopLog(folder + "/trajectory_pi0.csv", test::SyntheticClosedLoopLog(40));
  WriteClosedLoopLog(folder + "/trajectory_pi4.csv", test::SyntheticClosedLoopLog(30, 0.01, 2.0));
  const std::string page = folder + "/pages/view.html";  // a folder created for it
  ASSERT_EQ(RunAnimate({folder + "/trajectory_pi0.csv", folder + "/trajectory_pi4.csv", "--out", page}), 0);
  const std::string html = ReadPage(page);
  EXPECT_THAT(html, HasSubstr("<title>rcdpr animate: pi0, pi4</title>"));
  EXPECT_THAT(html, HasSubstr("\"label\":\"pi0\""));
  EXPECT_THAT(html, HasSubstr("\"label\":\"pi4\""));
  ASSERT_EQ(RunAnimate({folder + "/trajectory_pi0.csv", folder + "/trajectory_pi4.csv", "--labels", "ours,theirs",
                        "--title", "two runs", "--out", page}),
            0);
  const std::string relabelled = ReadPage(page);
  EXPECT_THAT(relabelled, HasSubstr("<title>two runs</title>"));
  EXPECT_THAT(relabelled, HasSubstr("\"label\":\"theirs\""));
}

// Bad data is exit status 1 and writes nothing, not a broken page; a wrong command line is 2.
TEST(AnimateCommand, WritesNoPageForAMalformedLog) {
  const std::string folder = PagesFolder("malformed");
  WriteClosedLoopLog(folder + "/good.csv", test::SyntheticClosedLoopLog(10));
  std::ofstream(folder + "/bad.csv") << "time,x\n0,0.4\n";
  const std::string page = folder + "/view.html";
  EXPECT_EQ(RunAnimate({folder + "/good.csv", folder + "/bad.csv", "--out", page}), 1);
  EXPECT_EQ(RunAnimate({folder + "/good.csv", folder + "/absent.csv", "--out", page}), 1);
  EXPECT_EQ(RunAnimate({"--out", page}), 2);
  EXPECT_EQ(RunAnimate({folder + "/good.csv", "--labels", "a,b", "--out", page}), 2);
  EXPECT_EQ(RunAnimate({folder + "/good.csv"}), 2);
  EXPECT_FALSE(std::filesystem::exists(page));
  EXPECT_EQ(RunAnimate({folder + "/good.csv", "--out", page}), 0);
  EXPECT_TRUE(std::filesystem::exists(page));
}

}  // namespace
}  // namespace rcdpr::experiments
