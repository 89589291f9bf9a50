#pragma once

#include <string>
#include <vector>

#include "cdpr/model/cdpr_model.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::experiments {

// The animated view of closed-loop runs of one robot: a single HTML file, its script, styles and
// data inline (nothing loaded from the network, no build step), that plays cdpr::ClosedLoop
// logs in a browser, offline. Each run gets a view of the frame: the rails, each slider's
// carriage at its realised position (ls1..ls4; its command ls_cmd as a dashed ghost), the four
// cables from carriage to attachment coloured and widened by tension (the limits on the legend),
// the platform rectangle at (x, y, phi), the desired path (dashed) and the actual trace so far.
// The views play together (play/pause, speed, a time scrubber, the time shown), side by side or
// overlaid in one frame, above timelines with a cursor at the current time: the position error
// and kappa and lambda of every run, the tensions and sliders of one (chosen on the page). The
// geometry is the robot's as given (CdprModel: anchors on the rails from the ends of the slider
// travel, attachments, platform size, frame, tension limits). The page is animation_page.html,
// .css and .js and animation_frame_view.js and animation_timelines.js beside this file, embedded at
// build time.
//
// What a view draws where, so that a test can check it: the frame [0, side]^2 fills a square
// canvas of kViewPixels CSS pixels (kOverlayPixels when overlaid) less kViewMarginPixels on each
// side, x to the right and y up,
//   u = margin + x s,   v = pixels - margin - y s,   s = (pixels - 2 margin) / side;
// at time t the page shows each run's last sample at or before t; a cable of tension tau is
//   kCableWidthMinPixels + (kCableWidthMaxPixels - kCableWidthMinPixels) f,
//   f = (tau - tau_min) / (tau_max - tau_min) clipped to [0, 1],
// pixels wide. Opened with the URL fragment #probe=T the page seeks to T, side by side, and writes
// into <pre id="probe"> a JSON line of the time shown, then one JSON line per run: what it drew
// (the platform's corners, the carriages, ghosts, attachments and cable widths, in CSS pixels, as
// passed to the canvas) and what its canvas shows (the centroid and principal axis of the pixels
// of the platform's fill colour, the centroid of each carriage's colour). Other fragments:
// #t=T (seek), #play (start playing), layout=overlay (e.g. #t=2&layout=overlay).
class AnimationPage {
 public:
  static constexpr int kViewPixels = 360;
  static constexpr int kOverlayPixels = 560;
  static constexpr int kViewMarginPixels = 18;
  static constexpr double kCableWidthMinPixels = 1.0;
  static constexpr double kCableWidthMaxPixels = 5.0;

  // The log columns the page embeds (time, then columns of ClosedLoop::LogColumnNames()), each as
  // its values in the shortest text that reads back to the same double.
  static const std::vector<std::string>& EmbeddedColumns();

  // `model`: the robot the runs were made with; `title` heads the page.
  AnimationPage(const cdpr::CdprModel& model, std::string title);

  // Adds a run: its ClosedLoop log and its label (and a description shown beside it). Throws
  // std::invalid_argument for a log that is not a ClosedLoop log, has no sample or holds a value
  // that is not finite, naming the label.
  void AddRun(const std::string& label, const systems::VectorLog& log, const std::string& description = "");
  int num_runs() const { return num_runs_; }

  // The page. Throws std::logic_error when no run was added.
  std::string Html() const;
  // Writes Html() to `path` (systems::WriteFileAtomically).
  void Write(const std::string& path) const;

 private:
  std::string title_;
  std::string robot_json_;
  std::string runs_json_;
  int num_runs_ = 0;
};

}  // namespace rcdpr::experiments
