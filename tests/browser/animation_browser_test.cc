// The animation page in a real browser: `rcdpr animate` writes a page of known logs, Debian's
// headless Chromium opens it from disk and the page reports what it drew and what its canvas shows
// (AnimationPage's probe); the positions are computed here from the logs, the robot's geometry
// (cdpr::CdprModel) and the view transform that animation_page.h documents. Skipped, with a
// message, where Chromium is not installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/model/cdpr_model.h"
#include "experiments/animation/animation_page.h"
#include "experiments/config/experiment_config.h"
#include "experiments/reporting/closed_loop_log.h"
#include "tests/test_utilities/synthetic_closed_loop_log.h"

namespace rcdpr {
namespace {

using experiments::AnimationPage;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

struct Output {
  int status = -1;
  std::string text;
};

// Runs a shell command: its exit status and standard output.
Output RunShell(const std::string& command) {
  Output output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return output;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) output.text.append(buffer, n);
  const int status = pclose(pipe);
  output.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

std::string Chromium() {
  const std::string path = RCDPR_CHROMIUM;
  return !path.empty() && access(path.c_str(), X_OK) == 0 ? path : "";
}

// The page's DOM after it loaded (and after `virtual_ms` of virtual time), from a fresh profile.
std::string DumpDom(const std::string& page, const std::string& fragment, int virtual_ms) {
  char profile[] = "/tmp/rcdpr-chromium-XXXXXX";
  if (mkdtemp(profile) == nullptr) return "";
  const std::string log = std::string(profile) + ".stderr";
  const Output output =
      RunShell("timeout 60 " + Quote(Chromium()) +
               " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
               " --disable-component-update --disable-sync --force-device-scale-factor=1 --window-size=1400,1000"
               " --user-data-dir=" +
               Quote(profile) + " --virtual-time-budget=" + std::to_string(virtual_ms) + " --dump-dom " +
               Quote("file://" + std::filesystem::absolute(page).string() + "#" + fragment) + " 2>" + Quote(log));
  std::ifstream errors(log);
  const std::string stderr_text((std::istreambuf_iterator<char>(errors)), std::istreambuf_iterator<char>());
  EXPECT_EQ(output.status, 0) << "chromium failed; its messages:\n" << stderr_text;
  std::filesystem::remove_all(profile);
  std::filesystem::remove(log);
  return output.text;
}

// One line of the probe: its numbers and strings by key.
struct ProbeLine {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
  double Get(const std::string& key) const {
    const auto found = numbers.find(key);
    EXPECT_NE(found, numbers.end()) << "the probe has no '" << key << "'";
    return found == numbers.end() ? NAN : found->second;
  }
};

std::vector<ProbeLine> ParseProbe(const std::string& dom) {
  std::smatch match;
  if (!std::regex_search(dom, match, std::regex("<pre id=\"probe\"[^>]*>([^<]*)</pre>"))) {
    ADD_FAILURE() << "no probe in the page's DOM:\n" << dom.substr(0, 2000);
    return {};
  }
  std::vector<ProbeLine> lines;
  std::istringstream text(match[1].str());
  const std::regex number("\"([a-z0-9_]+)\":(-?[0-9.]+(?:e[-+]?[0-9]+)?)");
  const std::regex string("\"([a-z0-9_]+)\":\"([^\"]*)\"");
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("{\"error\":", 0) == 0) ADD_FAILURE() << "the page failed: " << line;
    ProbeLine probe;
    for (std::sregex_iterator it(line.begin(), line.end(), number), end; it != end; ++it) {
      probe.numbers[(*it)[1]] = std::stod((*it)[2]);
    }
    for (std::sregex_iterator it(line.begin(), line.end(), string), end; it != end; ++it) {
      probe.strings[(*it)[1]] = (*it)[2];
    }
    lines.push_back(probe);
  }
  return lines;
}

class AnimationInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (Chromium().empty()) {
      GTEST_SKIP() << "Chromium not found ('" << RCDPR_CHROMIUM
                   << "'): the browser test needs Debian's chromium (.ci/install-deps installs it; re-configure)";
    }
    folder_ =
        ::testing::TempDir() + "animation_browser_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }

  // Writes the logs as trajectory_<label>.csv and animates them with the rcdpr tool.
  std::string Animate(const std::vector<std::pair<std::string, systems::VectorLog>>& runs) {
    std::string command = Quote(RCDPR_TOOL) + " animate";
    for (const auto& [label, log] : runs) {
      const std::string path = folder_ + "/trajectory_" + label + ".csv";
      experiments::WriteClosedLoopLog(path, log);
      command += " " + Quote(path);
    }
    std::string page = folder_ + "/view.html";
    const Output output = RunShell(command + " --out " + Quote(page) + " 2>&1");
    EXPECT_EQ(output.status, 0) << output.text;
    EXPECT_THAT(output.text, HasSubstr("wrote " + page));
    return page;
  }

  std::string folder_;
};

// The pixel of a point of the frame, as animation_page.h specifies the view.
Eigen::Vector2d Pixel(const Eigen::Vector2d& point, double frame_side_m) {
  const double pixels = AnimationPage::kViewPixels, margin = AnimationPage::kViewMarginPixels;
  const double scale = (pixels - 2 * margin) / frame_side_m;
  return {margin + point.x() * scale, pixels - margin - point.y() * scale};
}

// At the probed time each view shows its log's last sample at or before that time: the platform's
// corners, the carriages (realised and commanded) and the cable attachments where the robot's
// geometry puts them (to 1e-6 px as drawn), each cable as wide as its tension says; and what the
// canvas shows: the platform's fill centred on (x, y) and the carriages on their anchors within a
// pixel, the platform's long axis along phi within a pixel at its ends.
TEST_F(AnimationInBrowser, DrawsThePlatformAndCarriagesWhereTheLogPutsThem) {
  const std::vector<std::pair<std::string, systems::VectorLog>> runs = {
      {"pi0", test::SyntheticClosedLoopLog(301, 0.01, 0.0)},
      {"pi1", test::SyntheticClosedLoopLog(301, 0.01, 1.3)},
      {"pi2", test::SyntheticClosedLoopLog(200, 0.01, 2.6)}};  // ends before the probed time
  const std::string page = Animate(runs);
  const double probe_time_s = 2.345;
  const std::vector<ProbeLine> probe = ParseProbe(DumpDom(page, "probe=2.345", 500));
  ASSERT_EQ(probe.size(), runs.size() + 1);
  EXPECT_EQ(probe[0].strings.at("time_shown"), "t = 2.345 s / 3.000 s");
  EXPECT_EQ(probe[0].Get("device_pixel_ratio"), 1.0);

  const experiments::ExperimentConfig config =
      experiments::LoadExperimentConfig(std::string(RCDPR_SOURCE_DIR) + "/examples/config/default.yaml");
  const cdpr::CdprModel model(config.cdpr.robot);
  const cdpr::CdprParameters& robot = model.parameters();
  const double side = robot.frame_side_m;
  const double scale = (AnimationPage::kViewPixels - 2.0 * AnimationPage::kViewMarginPixels) / side;
  const auto row = [](const std::string& name) { return cdpr::ClosedLoop::LogRow(name); };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    SCOPED_TRACE("run " + runs[r].first);
    const ProbeLine& line = probe[r + 1];
    const systems::VectorLog& log = runs[r].second;
    int k = 0;
    while (k + 1 < log.num_samples() && log.sample_times()[k + 1] <= probe_time_s) ++k;
    EXPECT_EQ(line.strings.at("label"), runs[r].first);
    EXPECT_EQ(line.Get("sample"), k);
    EXPECT_EQ(line.Get("sample_time_s"), log.sample_times()[k]);
    const auto sample = log.data().col(k);
    const Eigen::Vector3d pose(sample[row("x")], sample[row("y")], sample[row("phi")]);
    const Eigen::Vector4d sliders = sample.segment<4>(row("ls1"));
    const Eigen::Vector4d commands = sample.segment<4>(row("ls_cmd1"));
    Eigen::Matrix2d rotation;
    rotation << std::cos(pose[2]), -std::sin(pose[2]), std::sin(pose[2]), std::cos(pose[2]);
    const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const cdpr::CableState cables = model.CalcCables(pose, sliders);
    const auto anchors = model.Anchors(sliders), ghosts = model.Anchors(commands);
    const auto expect_point = [&](const std::string& key, const Eigen::Vector2d& point, double tolerance_px) {
      const Eigen::Vector2d expected = Pixel(point, side);
      EXPECT_NEAR(line.Get(key + "_u"), expected.x(), tolerance_px) << key;
      EXPECT_NEAR(line.Get(key + "_v"), expected.y(), tolerance_px) << key;
    };
    for (int i = 0; i < 4; ++i) {
      const std::string n = std::to_string(i + 1);
      const Eigen::Vector2d body(signs[i][0] * robot.platform_width_m / 2, signs[i][1] * robot.platform_height_m / 2);
      expect_point("drawn_corner" + n, pose.head<2>() + rotation * body, 1e-6);
      expect_point("drawn_carriage" + n, anchors.col(i), 1e-6);
      expect_point("drawn_ghost" + n, ghosts.col(i), 1e-6);
      expect_point("drawn_attachment" + n, pose.head<2>() + cables.attachments_m.col(i), 1e-6);
      const double f = (sample[row("tau" + n)] - robot.tension_min_n) / (robot.tension_max_n - robot.tension_min_n);
      EXPECT_NEAR(line.Get("drawn_cable" + n + "_width"),
                  AnimationPage::kCableWidthMinPixels +
                      (AnimationPage::kCableWidthMaxPixels - AnimationPage::kCableWidthMinPixels) * f,
                  1e-9);
      EXPECT_GE(line.Get("painted_carriage" + n + "_pixels"), 40) << "carriage " << n << " is hardly painted";
      expect_point("painted_carriage" + n, anchors.col(i), 1.0);
    }
    const double area = robot.platform_width_m * robot.platform_height_m * scale * scale;
    EXPECT_GE(line.Get("painted_platform_pixels"), 0.7 * area);  // less its outline's pixels
    EXPECT_LE(line.Get("painted_platform_pixels"), area);
    expect_point("painted_centre", pose.head<2>(), 1.0);
    // The screen's v axis points down: the platform turns by -phi there (an axis: modulo pi).
    const double half_length_px = robot.platform_width_m / 2 * scale;
    EXPECT_NEAR(std::remainder(line.Get("painted_axis") + pose[2], std::acos(-1.0)), 0.0, 1.0 / half_length_px)
        << "painted axis " << line.Get("painted_axis") << " rad on the screen, phi = " << pose[2] << " rad";
  }
}

// The page plays (here in the browser's virtual time, overlaid), and says nothing went wrong.
TEST_F(AnimationInBrowser, PlaysTheRunsOverlaid) {
  const std::string page =
      Animate({{"pi0", test::SyntheticClosedLoopLog(301)}, {"pi3", test::SyntheticClosedLoopLog(301, 0.01, 1.0)}});
  const std::string dom = DumpDom(page, "play&layout=overlay", 1000);
  EXPECT_THAT(dom, Not(HasSubstr("{\"error\"")));
  std::smatch time;
  ASSERT_TRUE(std::regex_search(dom, time, std::regex("id=\"time\">t = ([0-9.]+) s / 3.000 s<")))
      << dom.substr(0, 3000);
  EXPECT_GT(std::stod(time[1]), 0.5) << "the page did not advance as it played for 1 s of virtual time";
  EXPECT_TRUE(std::regex_search(dom, std::regex("<figcaption><span[^>]*>pi0</span><span[^>]*>pi3</span>")))
      << "the runs are not in one view";
}

// A malformed log is a clear error from the tool (exit status 1, the file and line named) and
// no page, rather than a page that breaks in the browser (this needs no browser).
TEST(AnimateTool, AMalformedLogIsAnErrorNotABrokenPage) {
  const std::string folder = ::testing::TempDir() + "animation_browser_malformed";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string good = folder + "/trajectory_pi0.csv", bad = folder + "/trajectory_pi1.csv";
  experiments::WriteClosedLoopLog(good, test::SyntheticClosedLoopLog(5));
  std::ifstream source(good);
  std::string header, first, second;
  std::getline(source, header);
  std::getline(source, first);
  std::getline(source, second);
  std::ofstream(bad) << header << "\n" << second << "\n" << first << "\n";
  const std::string page = folder + "/view.html";
  const Output output =
      RunShell(Quote(RCDPR_TOOL) + " animate " + Quote(good) + " " + Quote(bad) + " --out " + Quote(page) + " 2>&1");
  EXPECT_EQ(output.status, 1);
  EXPECT_THAT(output.text, HasSubstr("rcdpr animate: error: " + bad +
                                     ":3: time 0 s does not come after 0.01 s of line 2 (times must increase)"));
  EXPECT_FALSE(std::filesystem::exists(page));
}

}  // namespace
}  // namespace rcdpr
