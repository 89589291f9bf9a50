#pragma once

#include <chrono>
#include <string>

namespace rcdpr::experiments {

// A one-line progress display on stderr ("label: 42% (ETA 3 s)"), shown only when stderr is a
// terminal and refreshed at most five times a second.
class Progress {
 public:
  Progress(std::string label, double total);
  void Update(double done);
  void Finish();

 private:
  std::string label_;
  double total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace rcdpr::experiments
