#include "experiments/animation/animation_page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>

#include "cdpr/closed_loop/closed_loop.h"
#include "tests/experiments/experiment_fixtures.h"
#include "tests/test_utilities/synthetic_closed_loop_log.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

cdpr::CdprModel DefaultModel() { return cdpr::CdprModel(test::ShippedExperimentConfig().cdpr.robot); }

// The page's data: the JSON text of its <script type="application/json">.
std::string PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"rcdpr-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return html.substr(begin + open.size(), end - begin - open.size());
}

// The numbers of the JSON array that follows `"key":[` at or after `from` in `json`.
std::vector<double> ArrayAfter(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string start = "\"" + key + "\":[";
  const std::size_t begin = json.find(start, from);
  EXPECT_NE(begin, std::string::npos) << key;
  if (begin == std::string::npos) return {};
  const char* cursor = json.data() + begin + start.size();
  std::vector<double> values;
  while (*cursor != ']') {
    double value = 0.0;
    const auto [stop, error] = std::from_chars(cursor, json.data() + json.size(), value);
    EXPECT_EQ(error, std::errc()) << key;
    values.push_back(value);
    cursor = stop + (*stop == ',' ? 1 : 0);
  }
  return values;
}

// Every embedded column reads back to the log's values, bit for bit, run by run.
TEST(AnimationPage, EmbedsTheLogsExactly) {
  AnimationPage page(DefaultModel(), "runs");
  const systems::VectorLog first = test::SyntheticClosedLoopLog(120, 0.01, 0.0);
  const systems::VectorLog second = test::SyntheticClosedLoopLog(90, 0.02, 1.0);
  page.AddRun("pi0", first, "first");
  page.AddRun("pi2", second, "second");
  EXPECT_EQ(page.num_runs(), 2);
  const std::string data = PageData(page.Html());
  const std::size_t second_run = data.find("\"label\":\"pi2\"");
  ASSERT_NE(second_run, std::string::npos);
  for (const auto& [log, from] : {std::pair{&first, data.find("\"label\":\"pi0\"")}, std::pair{&second, second_run}}) {
    for (const std::string& column : AnimationPage::EmbeddedColumns()) {
      const std::vector<double> values = ArrayAfter(data, column, from);
      ASSERT_EQ(static_cast<int>(values.size()), log->num_samples()) << column;
      for (int k = 0; k < log->num_samples(); ++k) {
        const double expected =
            column == "time" ? log->sample_times()[k] : log->data()(cdpr::ClosedLoop::LogRow(column), k);
        ASSERT_EQ(values[k], expected) << column << " at sample " << k;
      }
    }
  }
}

// The geometry is the configuration's: the default robot (docs/robot_model.md) (rails from
// (0.145, 0), (0.86, 0.145), (0.715, 0.86), (0, 0.715) along 0, pi/2, pi, 3pi/2 over a travel
// of 0.57 m), and another one with its frame, travel, platform and tension limits changed.
TEST(AnimationPage, DrawsTheRobotOfTheConfiguration) {
  AnimationPage page(DefaultModel(), "default");
  page.AddRun("pi0", test::SyntheticClosedLoopLog(3));
  const std::string data = PageData(page.Html());
  const double expected_rails[4][6] = {{0.145, 0, 0.715, 0, -0.08, 0.02},
                                       {0.86, 0.145, 0.86, 0.715, 0.08, 0.02},
                                       {0.715, 0.86, 0.145, 0.86, 0.08, -0.02},
                                       {0, 0.715, 0, 0.145, -0.08, -0.02}};
  std::size_t from = data.find("\"rails\":");
  for (const auto& rail : expected_rails) {
    const std::vector<double> start = ArrayAfter(data, "start", from), end = ArrayAfter(data, "end", from),
                              attachment = ArrayAfter(data, "attachment", from);
    ASSERT_EQ(start.size() + end.size() + attachment.size(), 6u);
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(start[j], rail[j], 1e-15);
      EXPECT_NEAR(end[j], rail[2 + j], 1e-15);
      EXPECT_NEAR(attachment[j], rail[4 + j], 1e-15);
    }
    from = data.find("\"attachment\":", from) + 1;
  }
  EXPECT_THAT(data, HasSubstr("\"frame_side_m\":0.86,\"platform_width_m\":0.16,\"platform_height_m\":0.04,"
                              "\"slider_min_m\":0,\"slider_max_m\":0.57,\"tension_min_n\":0.5,\"tension_max_n\":2,"));

  cdpr::CdprParameters other = test::ShippedExperimentConfig().cdpr.robot;
  other.frame_side_m = 1.2;
  other.slider_max_m = 0.4;
  other.platform_width_m = 0.2;
  other.tension_max_n = 3.5;
  other.cables[1].rail_origin_m = Eigen::Vector2d(1.2, 0.2);
  AnimationPage other_page(cdpr::CdprModel(other), "other");
  other_page.AddRun("pi0", test::SyntheticClosedLoopLog(3));
  const std::string other_data = PageData(other_page.Html());
  EXPECT_THAT(other_data, HasSubstr("\"frame_side_m\":1.2,\"platform_width_m\":0.2,"));
  EXPECT_THAT(other_data, HasSubstr("\"slider_max_m\":0.4,\"tension_min_n\":0.5,\"tension_max_n\":3.5,"));
  const std::size_t second_rail = other_data.find("\"start\":", other_data.find("\"start\":") + 1);
  EXPECT_THAT(ArrayAfter(other_data, "start", second_rail), ::testing::ElementsAre(1.2, 0.2));
  const std::vector<double> end = ArrayAfter(other_data, "end", second_rail);
  EXPECT_NEAR(end[0], 1.2, 1e-15);
  EXPECT_NEAR(end[1], 0.6, 1e-15);
}

// One file that needs nothing else: no address to load, the script and styles inline, every
// marker of the template filled, and labels that cannot break out of the data.
TEST(AnimationPage, IsSelfContained) {
  AnimationPage page(DefaultModel(), "a <title> & \"more\"");
  page.AddRun("</script><b>pi\"0\\", test::SyntheticClosedLoopLog(3), "line\nbreak");
  const std::string html = page.Html();
  EXPECT_THAT(html, Not(HasSubstr("://")));
  EXPECT_THAT(html, Not(HasSubstr("src=")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("@RCDPR_")));
  EXPECT_THAT(html, HasSubstr("<title>a &lt;title&gt; &amp; &quot;more&quot;</title>"));
  EXPECT_THAT(html, HasSubstr("'use strict';"));
  EXPECT_THAT(html, HasSubstr("function DrawRun("));         // animation_frame_view.js
  EXPECT_THAT(html, HasSubstr("function BuildTimelines("));  // animation_timelines.js
  EXPECT_THAT(html, HasSubstr("function Probe("));           // animation_page.js
  EXPECT_THAT(html, HasSubstr("figure.view {"));
  std::size_t scripts = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);
  EXPECT_THAT(PageData(html), HasSubstr("\"label\":\"\\u003c/script\\u003e\\u003cb\\u003epi\\\"0\\\\\""));
  EXPECT_THAT(PageData(html), HasSubstr("\"description\":\"line\\u000abreak\""));
}

TEST(AnimationPage, RejectsWhatIsNotAClosedLoopLog) {
  AnimationPage page(DefaultModel(), "bad");
  EXPECT_THAT([&] { page.Html(); }, ThrowsMessage<std::logic_error>(HasSubstr("AnimationPage::Html: no run to show")));
  EXPECT_THAT([&] { page.AddRun("short", systems::VectorLog(5)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("AnimationPage::AddRun: run 'short': a log of 5 signals, a ClosedLoop log has 32")));
  EXPECT_THAT([&] { page.AddRun("empty", test::SyntheticClosedLoopLog(0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("run 'empty': the log has no sample")));
  systems::VectorLog diverged = test::SyntheticClosedLoopLog(2);
  Eigen::VectorXd value = diverged.data().col(1);
  value[cdpr::ClosedLoop::LogRow("phi")] = std::nan("");
  diverged.AddSample(0.02, value);
  EXPECT_THAT([&] { page.AddRun("diverged", diverged); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("run 'diverged': phi is nan at sample 2")));
  EXPECT_EQ(page.num_runs(), 0);
}

}  // namespace
}  // namespace rcdpr::experiments
