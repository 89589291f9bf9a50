#include "experiments/commands/experiment_main.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiments/commands/command_line.h"
#include "experiments/controllers/built_in_controllers.h"

namespace rcdpr::experiments {
namespace {

int RunProgram(std::vector<std::string> arguments, const std::vector<Subcommand>& subcommands) {
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return RunSubcommands(static_cast<int>(argv.size()), argv.data(), subcommands);
}

TEST(ExperimentMain, MapsErrorsToExitStatuses) {
  std::string seen_program;
  const std::vector<Subcommand> subcommands = {
      {"ok", "succeeds",
       [&](const std::string& program, const std::vector<std::string>& arguments) {
         seen_program = program;
         return static_cast<int>(arguments.size());
       }},
      {"usage", "a usage error",
       [](const std::string&, const std::vector<std::string>&) -> int { throw UsageError("usage: wrong"); }},
      {"data", "bad data",
       [](const std::string&, const std::vector<std::string>&) -> int { throw std::runtime_error("bad data"); }}};
  EXPECT_EQ(RunProgram({"/some/where/my_program", "ok", "a", "b"}, subcommands), 2);
  EXPECT_EQ(seen_program, "my_program");
  EXPECT_EQ(RunProgram({"my_program", "usage"}, subcommands), 2);
  EXPECT_EQ(RunProgram({"my_program", "data"}, subcommands), 1);
  EXPECT_EQ(RunProgram({"my_program", "fly"}, subcommands), 2);
  EXPECT_EQ(RunProgram({"my_program"}, subcommands), 2);
  EXPECT_EQ(RunProgram({"my_program", "--help"}, subcommands), 0);
}

TEST(ExperimentMain, OffersEveryCommandOfTheToolOverARegistry) {
  const ControllerRegistry registry = BuiltInControllers();
  const std::vector<Subcommand> subcommands = ExperimentSubcommands(registry);
  ASSERT_EQ(subcommands.size(), 9u);
  EXPECT_EQ(subcommands[0].name, "simulate");
  EXPECT_EQ(subcommands[1].name, "graph");
  EXPECT_EQ(subcommands[2].name, "prior");
  EXPECT_EQ(subcommands[3].name, "train");
  EXPECT_EQ(subcommands[4].name, "sweep");
  EXPECT_EQ(subcommands[5].name, "convert-policy");
  EXPECT_EQ(subcommands[6].name, "compare");
  EXPECT_EQ(subcommands[7].name, "robustness");
  EXPECT_EQ(subcommands[8].name, "animate");
  EXPECT_EQ(RunProgram({"my_program", "sweep", "--seeds", "3-1", "--out", ::testing::TempDir()}, subcommands), 2);
  EXPECT_EQ(RunProgram({"my_program", "compare", "--help"}, subcommands), 0);
  EXPECT_EQ(RunProgram({"my_program", "robustness", "--help"}, subcommands), 0);
  EXPECT_EQ(RunProgram({"my_program", "compare", "--only", "pi0,mine", "--out", ::testing::TempDir()}, subcommands), 2);
  EXPECT_EQ(RunProgram({"my_program", "simulate", "--controller", "mine", "--out", ::testing::TempDir()}, subcommands),
            2);
}

}  // namespace
}  // namespace rcdpr::experiments
