#include "systems/framework/periodic_event.h"

#include <algorithm>
#include <cmath>

namespace rcdpr::systems {

double PeriodicEventTime(double offset_s, double period_s, long index) {
  const double time_s = offset_s + static_cast<double>(index) * period_s;
  return std::abs(time_s) < 1e6 ? std::nearbyint(time_s * 1e9) / 1e9 : time_s;
}

bool SameInstant(double a_s, double b_s) {
  constexpr double kRelativeTimeTolerance = 1e-12;
  return std::abs(a_s - b_s) <= kRelativeTimeTolerance * std::max({1.0, std::abs(a_s), std::abs(b_s)});
}

}  // namespace rcdpr::systems
