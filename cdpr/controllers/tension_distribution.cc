#include "cdpr/controllers/tension_distribution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rcdpr::cdpr {
namespace {

// The alpha minimising the sum over cables of the squared distance of p_i + alpha z_i outside
// [low, high]. Each term is convex and zero between its two breakpoints, so the sum is convex and
// its minimum lies between the smallest and the largest breakpoint; golden-section search finds it.
double LeastViolationAlpha(const Eigen::Vector4d& p, const Eigen::Vector4d& z, double low, double high) {
  auto violation = [&](double alpha) {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double t = p[i] + alpha * z[i];
      const double excess = t < low ? low - t : (t > high ? t - high : 0.0);
      sum += excess * excess;
    }
    return sum;
  };
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (int i = 0; i < 4; ++i) {
    if (z[i] == 0.0) continue;
    for (double bound : {low, high}) {
      a = std::min(a, (bound - p[i]) / z[i]);
      b = std::max(b, (bound - p[i]) / z[i]);
    }
  }
  if (!(a <= b)) return 0.0;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++iteration) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (violation(c) <= violation(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TensionSolution TensionDistribution::Solve(const PullingMap& pulling_map, const Eigen::Vector3d& wrench) const {
  const double low = model_.parameters().tension_min_n, high = model_.parameters().tension_max_n;
  TensionSolution solution;
  const TensionInterval interval = model_.CalcTensionInterval(pulling_map, wrench);
  if (interval.degenerate) {
    solution.tensions_n.setConstant(low);
    return solution;
  }
  double alpha;
  if (!interval.empty) {
    alpha = std::clamp(0.0, interval.alpha_min, interval.alpha_max);
    solution.feasible = true;
  } else {
    alpha = LeastViolationAlpha(interval.particular, interval.null_vector, low, high);
  }
  solution.tensions_n = (interval.particular + alpha * interval.null_vector).cwiseMax(low).cwiseMin(high);
  return solution;
}

}  // namespace rcdpr::cdpr
