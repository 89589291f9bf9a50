// The dependency direction of the libraries, and of the rooms inside them, checked on every
// #include "..." of the library sources (docs/architecture.md, "Layers"). A library may include
// itself and the libraries listed before it; inside a library, a room (sub-folder) may include
// itself and the rooms listed before it. An include of a folder the table does not know fails too,
// so that a new room is placed in the order when it is made.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rcdpr::test {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

struct Library {
  std::string folder;
  std::vector<std::string> rooms;  // lowest first; empty: a library without rooms
};

// Lowest first.
const std::vector<Library>& ProjectLayers() {
  static const std::vector<Library> layers = {
      {"systems", {"math", "framework", "analysis", "primitives", "plants", "io", "config"}},
      {"diagrams", {}},
      {"learning", {"common", "networks", "config", "replay", "environments", "off_policy", "td3", "imitation"}},
      {"cdpr", {"model", "blocks", "controllers", "config", "closed_loop", "learning"}},
      {"optim", {}},
      {"experiments",
       {"reporting", "parallel", "config", "training", "controllers", "imitation", "comparison", "robustness",
        "animation", "commands"}},
  };
  return layers;
}

// Where a path of the tree sits: the index of its library and of its room (-1: none or unknown).
struct Place {
  int library = -1;
  int room = -1;
  bool known = false;
};

Place PlaceOf(const std::string& path, const std::vector<Library>& layers) {
  const size_t slash = path.find('/');
  const std::string folder = path.substr(0, slash);
  for (size_t l = 0; l < layers.size(); ++l) {
    if (layers[l].folder != folder) continue;
    Place place{static_cast<int>(l), -1, layers[l].rooms.empty()};
    if (layers[l].rooms.empty()) return place;
    const size_t next = path.find('/', slash + 1);
    if (slash == std::string::npos || next == std::string::npos) return place;
    const std::string room = path.substr(slash + 1, next - slash - 1);
    for (size_t r = 0; r < layers[l].rooms.size(); ++r) {
      if (layers[l].rooms[r] == room) return {place.library, static_cast<int>(r), true};
    }
    return place;
  }
  return {};
}

// The header of a quoted include line (`#include "a/b.h"`, spaces allowed around `#`), else "".
// (By hand: GCC 12 warns falsely inside <regex> under the sanitizer build.)
std::string QuotedInclude(const std::string& line) {
  std::size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return "";
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return "";
  at = line.find_first_not_of(" \t", at + 7);
  if (at == std::string::npos || line[at] != '"') return "";
  const std::size_t end = line.find('"', at + 1);
  return end == std::string::npos || end == at + 1 ? "" : line.substr(at + 1, end - at - 1);
}

// Every include of a library source under `root` that goes the wrong way, as
// "file:line: includes header (reason)".
std::vector<std::string> FindWrongIncludes(const fs::path& root, const std::vector<Library>& layers) {
  std::vector<std::string> problems;
  for (const Library& library : layers) {
    if (!fs::exists(root / library.folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / library.folder)) {
      const std::string extension = entry.path().extension().string();
      if (!entry.is_regular_file() || (extension != ".h" && extension != ".cc")) continue;
      const std::string file = fs::relative(entry.path(), root).generic_string();
      const Place from = PlaceOf(file, layers);
      if (!from.known) {
        problems.push_back(file + ": its folder is not in the layer table");
        continue;
      }
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        const std::string header = QuotedInclude(line);
        if (header.empty()) continue;
        const Place to = PlaceOf(header, layers);
        if (to.library < 0) continue;  // not a library header (generated, python/, tests/)
        std::string reason;
        if (!to.known) {
          reason = "the header's folder is not in the layer table";
        } else if (to.library > from.library) {
          reason = "library " + layers[to.library].folder + " is above " + layers[from.library].folder;
        } else if (to.library == from.library && to.room > from.room) {
          reason = "room " + layers[to.library].rooms[to.room] + " is above " + layers[from.library].rooms[from.room];
        } else {
          continue;
        }
        problems.push_back(file + ":" + std::to_string(number) + ": includes " + header + " (" + reason + ")");
      }
    }
  }
  return problems;
}

void WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

class IncludeLayers : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rcdpr_include_layers_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    WriteFile(root_ / "systems/framework/system.h", "#pragma once\n#include <vector>\n");
    WriteFile(root_ / "cdpr/model/cdpr_model.h", "#pragma once\n#include \"systems/framework/system.h\"\n");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST(IncludeLayersOfTheProject, EveryIncludeGoesDownward) {
  EXPECT_THAT(FindWrongIncludes(RCDPR_SOURCE_DIR, ProjectLayers()), IsEmpty());
}

TEST_F(IncludeLayers, AcceptsATreeWhoseIncludesGoDown) {
  EXPECT_THAT(FindWrongIncludes(root_, ProjectLayers()), IsEmpty());
}

TEST_F(IncludeLayers, AFrameworkFileIncludingARobotHeaderFails) {
  WriteFile(root_ / "systems/framework/context.h", "#pragma once\n\n#include \"cdpr/model/cdpr_model.h\"\n");
  EXPECT_THAT(FindWrongIncludes(root_, ProjectLayers()),
              ElementsAre("systems/framework/context.h:3: includes cdpr/model/cdpr_model.h (library cdpr is above "
                          "systems)"));
}

TEST_F(IncludeLayers, ARoomIncludingAHigherRoomOfItsLibraryFails) {
  WriteFile(root_ / "cdpr/closed_loop/closed_loop.h", "#pragma once\n");
  WriteFile(root_ / "cdpr/model/pose_quality.cc", "#include \"cdpr/closed_loop/closed_loop.h\"\n");
  EXPECT_THAT(FindWrongIncludes(root_, ProjectLayers()),
              ElementsAre(HasSubstr("cdpr/model/pose_quality.cc:1: includes cdpr/closed_loop/closed_loop.h (room "
                                    "closed_loop is above model)")));
}

TEST_F(IncludeLayers, AFolderOutsideTheTableFails) {
  WriteFile(root_ / "learning/sac/sac_agent.h", "#pragma once\n");
  WriteFile(root_ / "experiments/training/agent_training.cc", "#include \"learning/sac/sac_agent.h\"\n");
  EXPECT_THAT(
      FindWrongIncludes(root_, ProjectLayers()),
      UnorderedElementsAre("experiments/training/agent_training.cc:1: includes learning/sac/sac_agent.h (the header's "
                           "folder is not in the layer table)",
                           "learning/sac/sac_agent.h: its folder is not in the layer table"));
}

}  // namespace
}  // namespace rcdpr::test
