#include "experiments/reporting/progress.h"

#include <unistd.h>

#include <cstdio>

namespace rcdpr::experiments {

Progress::Progress(std::string label, double total)
    : label_(std::move(label)),
      total_(total),
      enabled_(isatty(STDERR_FILENO) == 1 && total > 0.0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::Update(double done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double fraction = done / total_;
  const double eta_s = fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s: %3.0f%% (ETA %.0f s)   ", label_.c_str(), 100.0 * fraction, eta_s);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (enabled_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size()) + 24, "");
}

}  // namespace rcdpr::experiments
