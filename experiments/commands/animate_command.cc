#include "experiments/commands/animate_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "experiments/animation/animation_page.h"
#include "experiments/commands/command_line.h"
#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "experiments/reporting/closed_loop_log.h"
#include "experiments/reporting/text_format.h"

namespace rcdpr::experiments {

std::string LabelOfLog(const std::string& log_csv) {
  const std::filesystem::path path(log_csv);
  std::string stem = path.stem().string();
  const std::string prefix = "trajectory_";
  if (stem.size() > prefix.size() && stem.compare(0, prefix.size(), prefix) == 0) return stem.substr(prefix.size());
  std::string folder = path.parent_path().filename().string();
  if (stem == "log" && !folder.empty() && folder != "." && folder != "..") return folder;
  return stem;
}

int RunAnimateCommand(const std::string& program, const std::vector<std::string>& arguments) {
  CommandLine line(
      program + " animate",
      "Writes one self-contained HTML page (script, styles and data inline; it opens from disk, offline)\n"
      "that plays closed-loop logs (simulate's log.csv, compare's trajectory_<controller>.csv) on the\n"
      "robot of --config: the frame and rails, the carriages at the realised sliders (dashed: their\n"
      "commands), the cables coloured and widened by tension, the platform, the desired path and the\n"
      "actual trace; play/pause, speed, a time scrubber; the runs side by side or overlaid; timelines of\n"
      "the position error, tensions, sliders, kappa and lambda. A log is labelled with its controller\n"
      "(trajectory_<controller>.csv), its folder (DIR/log.csv) or its file name, unless --labels.",
      {{"out", "FILE.html", "the page to write (its folder is created if needed)", "", true},
       {"config", "FILE", "the configuration the runs were made with (YAML)", ShippedPath("config/default.yaml")},
       {"labels", "LIST", "comma-separated labels, one per log, in order", ""},
       {"title", "TEXT", "the page's title (default: the command and the labels)", ""}},
      {"LOG.csv", "closed-loop logs (column time, then the ClosedLoop log columns)", 1});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const std::vector<std::string>& logs = line.operands();
  std::vector<std::string> labels;
  if (line.Has("labels")) {
    labels = line.GetList("labels");
    if (labels.size() != logs.size()) {
      throw UsageError(line.command() + ": '--labels' gives " + std::to_string(labels.size()) + " labels for " +
                       std::to_string(logs.size()) + " logs");
    }
  } else {
    for (const std::string& log : logs) labels.push_back(LabelOfLog(log));
  }
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  AnimationPage page(cdpr::CdprModel(config.cdpr.robot),
                     line.Has("title") ? line.Get("title") : line.command() + ": " + Join(labels, ", "));
  for (std::size_t i = 0; i < logs.size(); ++i) {
    page.AddRun(labels[i], ReadClosedLoopLog(logs[i], config.cdpr), logs[i]);
  }
  const std::string out = line.Get("out");
  const std::filesystem::path folder = std::filesystem::path(out).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  page.Write(out);
  std::printf("wrote %s (%s)\n", out.c_str(), Join(labels, ", ").c_str());
  return 0;
}

}  // namespace rcdpr::experiments
