#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// `<program> animate LOG.csv [LOG.csv ...] --out FILE.html`: the animated, interactive page of
// closed-loop logs (AnimationPage; see its --help), one self-contained HTML file that opens in a
// browser offline. Every log is read and checked before the page is written (a malformed one is
// a std::runtime_error naming its file and line, and no page is written); the robot is the one of
// --config. Throws UsageError for a wrong command line.
int RunAnimateCommand(const std::string& program, const std::vector<std::string>& arguments);

// The label a log gets on the page from its path: compare's trajectory_<controller>.csv gives
// <controller>; simulate's DIR/log.csv gives DIR's name; any other file its name without ".csv".
std::string LabelOfLog(const std::string& log_csv);

}  // namespace rcdpr::experiments
