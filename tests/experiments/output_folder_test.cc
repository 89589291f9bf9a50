#include "experiments/reporting/output_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace rcdpr::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path Folder(const std::string& name) {
  fs::path path = ::testing::TempDir() + "output_folder_" + name;
  fs::remove_all(path);
  fs::create_directories(path);
  return path;
}

void Touch(const fs::path& file) { std::ofstream(file) << "x\n"; }

std::string Read(const fs::path& file) {
  std::ostringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

TEST(OutputFolder, RemovesTheEarlierRunsOutputsAndNothingElse) {
  const fs::path folder = Folder("earlier");
  Touch(folder / "summary.csv");
  Touch(folder / "trajectory_pi1.csv");    // this command's name, no manifest needed
  Touch(folder / "summary.csv.tmp.4242");  // the temporary of one, left by a run cut off
  Touch(folder / "notes.txt.tmp.4242");    // the user's
  Touch(folder / "robustness.csv");        // another command's output, listed in its manifest
  Touch(folder / "notes.txt");             // the user's
  Touch(folder / "trajectory_notes.txt");  // not this command's pattern
  Touch(folder.parent_path() / "outside.txt");
  std::ofstream(folder / OutputFolder::kManifest) << "command: rcdpr robustness\nstatus: complete\n"
                                                  << "file: robustness.csv\nfile: ../outside.txt\nfile: gone.csv\n";
  const OutputFolder claimed(folder, "rcdpr compare --only pi0", {"summary.csv", "trajectory_*.csv"});
  EXPECT_FALSE(fs::exists(folder / "summary.csv"));
  EXPECT_FALSE(fs::exists(folder / "trajectory_pi1.csv"));
  EXPECT_FALSE(fs::exists(folder / "summary.csv.tmp.4242"));
  EXPECT_TRUE(fs::exists(folder / "notes.txt.tmp.4242"));
  EXPECT_FALSE(fs::exists(folder / "robustness.csv"));
  EXPECT_TRUE(fs::exists(folder / "notes.txt"));
  EXPECT_TRUE(fs::exists(folder / "trajectory_notes.txt"));
  EXPECT_TRUE(fs::exists(folder.parent_path() / "outside.txt"));  // a manifest names files in its folder only
  EXPECT_THAT(Read(folder / OutputFolder::kManifest),
              HasSubstr("command: rcdpr compare --only pi0\nstatus: running\n"));
  EXPECT_THAT(Read(folder / OutputFolder::kManifest), ::testing::Not(HasSubstr("file: ")));

  Touch(folder / "trajectory_pi0.csv");
  Touch(folder / "summary.csv");
  EXPECT_THAT(claimed.Finish(), ElementsAre("summary.csv", "trajectory_pi0.csv"));
  EXPECT_EQ(Read(folder / OutputFolder::kManifest),
            "# What the last run wrote into this folder; the next run into it removes these files first.\n"
            "command: rcdpr compare --only pi0\nstatus: complete\nfile: summary.csv\nfile: trajectory_pi0.csv\n");
}

TEST(OutputFolder, CreatesItsFolderOrSaysWhyNot) {
  const fs::path folder = Folder("create") / "a" / "b";
  const OutputFolder claimed(folder, "rcdpr simulate", {"log.csv"});
  EXPECT_TRUE(fs::is_directory(folder));
  const fs::path file = Folder("file") / "taken";
  Touch(file);
  EXPECT_THAT([&] { OutputFolder(file, "rcdpr simulate", {"log.csv"}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("--out: cannot create the folder '" + file.string() + "'")));
}

TEST(OutputFolder, LeavesFoldersOfOutputNamesAlone) {
  const fs::path folder = Folder("subfolder");
  fs::create_directories(folder / "trajectory_mine.csv");
  const OutputFolder claimed(folder, "rcdpr compare", {"trajectory_*.csv"});
  EXPECT_TRUE(fs::is_directory(folder / "trajectory_mine.csv"));
  EXPECT_TRUE(claimed.Finish().empty());
}

}  // namespace
}  // namespace rcdpr::experiments
