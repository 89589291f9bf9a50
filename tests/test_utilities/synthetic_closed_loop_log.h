#pragma once

#include <cmath>
#include <string>

#include "cdpr/closed_loop/closed_loop.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::test {

// A ClosedLoop log of a known motion of the default robot, for tests of what reads or draws logs:
// samples every `period_s` from t = 0; the platform near the frame's centre turning by up to
// 0.3 rad, tensions within [0.55, 1.95] N and sliders within [0.035, 0.535] m (inside the default
// limits and travel), commands 2 cm off. `phase` makes runs differ.
inline systems::VectorLog SyntheticClosedLoopLog(int samples, double period_s = 0.01, double phase = 0.0) {
  const int size = static_cast<int>(cdpr::ClosedLoop::LogColumnNames().size());
  systems::VectorLog log(size, samples);
  Eigen::VectorXd value(size);
  const auto set = [&](const std::string& name, double v) { value[cdpr::ClosedLoop::LogRow(name)] = v; };
  for (int k = 0; k < samples; ++k) {
    const double t = k * period_s;
    set("x_d", 0.43 + 0.12 * std::cos(0.8 * t));
    set("y_d", 0.43 + 0.10 * std::sin(1.1 * t));
    set("phi_d", 0.0);
    set("x", 0.43 + 0.12 * std::cos(0.8 * t) + 0.004 * std::sin(3 * t + phase));
    set("y", 0.43 + 0.10 * std::sin(1.1 * t) + 0.003 * std::cos(2 * t + phase));
    set("phi", 0.3 * std::sin(0.9 * t + phase));
    for (const char* suffix : {"", "_d", "_m"}) {
      set(std::string("vx") + suffix, -0.096 * std::sin(0.8 * t));
      set(std::string("vy") + suffix, 0.11 * std::cos(1.1 * t));
      set(std::string("wphi") + suffix, 0.27 * std::cos(0.9 * t + phase));
    }
    set("x_m", 0.43 + 0.12 * std::cos(0.8 * t) + 0.001);
    set("y_m", 0.43 + 0.10 * std::sin(1.1 * t) - 0.001);
    set("phi_m", 0.3 * std::sin(0.9 * t + phase) + 0.001);
    for (int i = 1; i <= 4; ++i) {
      const double ls = 0.285 + 0.25 * std::sin(0.7 * t + i + phase);
      set("tau" + std::to_string(i), 1.25 + 0.7 * std::sin(t + i + phase));
      set("ls" + std::to_string(i), ls);
      set("ls_cmd" + std::to_string(i), ls + 0.02 * std::cos(t + i));
    }
    set("kappa", 0.5 + 0.2 * std::sin(t));
    set("lambda", 0.8 + 0.1 * std::cos(t));
    log.AddSample(t, value);
  }
  return log;
}

}  // namespace rcdpr::test
