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

}  // namespace
}  // namespace rcdpr::experiments
