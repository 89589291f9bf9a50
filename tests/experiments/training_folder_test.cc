#include "experiments/training/training_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Folder(const std::string& name) {
  std::string path = ::testing::TempDir() + "training_folder_" + name;
  std::filesystem::remove_all(path);
  return path;
}

TEST(TrainingFolder, OneRunAtATime) {
  const std::string folder = Folder("busy");
  {
    const TrainingFolder first(folder, "", false);
    EXPECT_TRUE(std::filesystem::is_directory(folder));
    EXPECT_THAT(
        [&] { TrainingFolder second(folder, "", false); },
        ThrowsMessage<std::runtime_error>(HasSubstr(folder + ": another training run is writing to this folder")));
  }
  EXPECT_NO_THROW(TrainingFolder again(folder, "", false));  // released with the first
}

TEST(TrainingFolder, KeepsAnEarlierRunUnlessResumedOrReplaced) {
  const std::string folder = Folder("earlier");
  std::filesystem::create_directories(folder);
  const std::string checkpoint = folder + "/checkpoint.ckpt";
  std::ofstream(checkpoint) << "a run";
  EXPECT_THAT([&] { TrainingFolder fresh(folder, "", false); },
              ThrowsMessage<std::runtime_error>(HasSubstr(folder + ": holds a training run (" + checkpoint +
                                                          "); continue it with --resume " + checkpoint +
                                                          ", or replace it with --force")));
  EXPECT_THAT([&] { TrainingFolder elsewhere(folder, "/some/other/checkpoint.ckpt", false); },
              ThrowsMessage<std::runtime_error>(HasSubstr("holds a training run")));
  EXPECT_NO_THROW(TrainingFolder resumed(folder, folder + "/./checkpoint.ckpt", false));
  EXPECT_NO_THROW(TrainingFolder replaced(folder, "", true));
}

// D2: a folder with an earlier run's outputs but no checkpoint (copied, or its checkpoint deleted)
// is no less an earlier run.
TEST(TrainingFolder, KeepsTheOutputsOfARunWithoutItsCheckpoint) {
  const std::string folder = Folder("outputs");
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/best.policy") << "an actor";
  std::ofstream(folder + "/training.txt") << "a record";
  EXPECT_THAT([&] { TrainingFolder fresh(folder, "", false); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  folder + ": holds the outputs of an earlier run (best.policy, training.txt) and no checkpoint.ckpt "
                           "to continue it from; replace them with --force, or choose another --out")));
  EXPECT_THAT([&] { TrainingFolder elsewhere(folder, "/some/other/checkpoint.ckpt", false); },
              ThrowsMessage<std::runtime_error>(HasSubstr("holds the outputs of an earlier run")));
  EXPECT_NO_THROW(TrainingFolder replaced(folder, "", true));
  std::ofstream(folder + "/notes.txt") << "the user's own file";
  std::filesystem::remove(folder + "/best.policy");
  std::filesystem::remove(folder + "/training.txt");
  EXPECT_NO_THROW(TrainingFolder unrelated(folder, "", false));  // only a run's own files count
}

}  // namespace
}  // namespace rcdpr::experiments
