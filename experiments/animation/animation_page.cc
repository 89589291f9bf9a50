#include "experiments/animation/animation_page.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cdpr/closed_loop/closed_loop.h"
#include "experiments/animation/animation_page_assets.h"
#include "systems/io/atomic_file.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

// A string as JSON text that may stand inside a <script> element: '<', '>' and '&' are escaped
// too, so that no label can end the element ("</script>") or start a comment.
std::string JsonString(const std::string& text) {
  std::string json = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      json += '\\';
      json += c;
    } else if (byte < 0x20 || c == '<' || c == '>' || c == '&') {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", byte);
      json += escaped;
    } else {
      json += c;
    }
  }
  return json + "\"";
}

std::string JsonPoint(const Eigen::Vector2d& point) {
  return "[" + systems::FormatShortest(point.x()) + "," + systems::FormatShortest(point.y()) + "]";
}

std::string EscapeHtml(const std::string& text) {
  std::string html;
  for (const char c : text) {
    switch (c) {
      case '&': html += "&amp;"; break;
      case '<': html += "&lt;"; break;
      case '>': html += "&gt;"; break;
      case '"': html += "&quot;"; break;
      default: html += c;
    }
  }
  return html;
}

std::string RobotJson(const cdpr::CdprModel& model) {
  const cdpr::CdprParameters& p = model.parameters();
  const auto number = [](double value) { return systems::FormatShortest(value); };
  std::string json =
      "{\"frame_side_m\":" + number(p.frame_side_m) + ",\"platform_width_m\":" + number(p.platform_width_m) +
      ",\"platform_height_m\":" + number(p.platform_height_m) + ",\"slider_min_m\":" + number(p.slider_min_m) +
      ",\"slider_max_m\":" + number(p.slider_max_m) + ",\"tension_min_n\":" + number(p.tension_min_n) +
      ",\"tension_max_n\":" + number(p.tension_max_n) + ",\"rails\":[";
  for (int i = 0; i < cdpr::kNumCables; ++i) {
    json += std::string(i ? "," : "") + "{\"start\":" + JsonPoint(model.Anchor(i, p.slider_min_m)) +
            ",\"end\":" + JsonPoint(model.Anchor(i, p.slider_max_m)) +
            ",\"attachment\":" + JsonPoint(p.cables[i].attachment_m) + "}";
  }
  return json + "]}";
}

}  // namespace

const std::vector<std::string>& AnimationPage::EmbeddedColumns() {
  static const std::vector<std::string> columns = {"time",    "x_d",     "y_d",     "x",       "y",     "phi",   "tau1",
                                                   "tau2",    "tau3",    "tau4",    "ls1",     "ls2",   "ls3",   "ls4",
                                                   "ls_cmd1", "ls_cmd2", "ls_cmd3", "ls_cmd4", "kappa", "lambda"};
  return columns;
}

AnimationPage::AnimationPage(const cdpr::CdprModel& model, std::string title)
    : title_(std::move(title)), robot_json_(RobotJson(model)) {}

void AnimationPage::AddRun(const std::string& label, const systems::VectorLog& log, const std::string& description) {
  const std::string what = "AnimationPage::AddRun: run '" + label + "'";
  const int signals = static_cast<int>(cdpr::ClosedLoop::LogColumnNames().size());
  if (log.size() != signals) {
    throw std::invalid_argument(what + ": a log of " + std::to_string(log.size()) + " signals, a ClosedLoop log has " +
                                std::to_string(signals));
  }
  if (log.num_samples() == 0) throw std::invalid_argument(what + ": the log has no sample");
  std::string json = std::string(num_runs_ ? "," : "") + "{\"label\":" + JsonString(label) +
                     ",\"description\":" + JsonString(description) + ",\"columns\":{";
  for (const std::string& column : EmbeddedColumns()) {
    const bool time = column == "time";
    const Eigen::VectorXd values = time ? Eigen::VectorXd(log.sample_times())
                                        : Eigen::VectorXd(log.data().row(cdpr::ClosedLoop::LogRow(column)).transpose());
    json += std::string(time ? "" : ",") + "\"" + column + "\":[";
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k])) {
        throw std::invalid_argument(what + ": " + column + " is " + systems::FormatShortest(values[k]) + " at sample " +
                                    std::to_string(k));
      }
      json += (k ? "," : "") + systems::FormatShortest(values[k]);
    }
    json += "]";
  }
  runs_json_ += json + "}}";
  ++num_runs_;
}

std::string AnimationPage::Html() const {
  if (num_runs_ == 0) throw std::logic_error("AnimationPage::Html: no run to show");
  const std::string view = "{\"pixels\":" + std::to_string(kViewPixels) +
                           ",\"overlay_pixels\":" + std::to_string(kOverlayPixels) +
                           ",\"margin_px\":" + std::to_string(kViewMarginPixels) +
                           ",\"cable_width_min_px\":" + systems::FormatShortest(kCableWidthMinPixels) +
                           ",\"cable_width_max_px\":" + systems::FormatShortest(kCableWidthMaxPixels) + "}";
  const std::string data = "{\"title\":" + JsonString(title_) + ",\"view\":" + view + ",\"robot\":" + robot_json_ +
                           ",\"runs\":[" + runs_json_ + "]}";
  // Each @RCDPR_<NAME>@ of the template takes its text; what is put in is not searched again.
  const std::string_view page = internal::kAnimationPageHtml;
  std::string html;
  std::size_t from = 0;
  for (std::size_t at = page.find("@RCDPR_"); at != std::string_view::npos; at = page.find("@RCDPR_", from)) {
    const std::size_t end = page.find('@', at + 1);
    if (end == std::string_view::npos) throw std::logic_error("AnimationPage: an unterminated marker in the template");
    const std::string_view marker = page.substr(at, end + 1 - at);
    html += page.substr(from, at - from);
    if (marker == "@RCDPR_TITLE@") {
      html += EscapeHtml(title_);
    } else if (marker == "@RCDPR_STYLE@") {
      html += internal::kAnimationPageCss;
    } else if (marker == "@RCDPR_SCRIPT@") {
      // One scope for the three (see animation_page.js).
      html += std::string(internal::kAnimationFrameViewJs) + "\n" + std::string(internal::kAnimationTimelinesJs) +
              "\n" + std::string(internal::kAnimationPageJs);
    } else if (marker == "@RCDPR_DATA@") {
      html += data;
    } else {
      throw std::logic_error("AnimationPage: unknown marker " + std::string(marker) + " in the template");
    }
    from = end + 1;
  }
  return html + std::string(page.substr(from));
}

void AnimationPage::Write(const std::string& path) const {
  systems::WriteFileAtomically(path, Html(), "AnimationPage");
}

}  // namespace rcdpr::experiments
