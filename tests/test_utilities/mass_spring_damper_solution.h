#pragma once

#include <cmath>

#include <Eigen/Core>

namespace rcdpr::test {

// Closed-form response of the underdamped m x'' + c x' + k x = f (f constant) from (x0, v0) after
// time t: the equilibrium f/k plus the decaying oscillation of the initial offset.
inline Eigen::Vector2d MassSpringDamperSolution(double m, double c, double k, double f, double x0, double v0,
                                                double t) {
  const double wn = std::sqrt(k / m);
  const double zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double sigma = zeta * wn;
  const double e0 = x0 - f / k;
  const double a = e0;
  const double b = (v0 + sigma * e0) / wd;
  const double decay = std::exp(-sigma * t);
  const double x = f / k + decay * (a * std::cos(wd * t) + b * std::sin(wd * t));
  const double v = decay * ((-sigma * a + wd * b) * std::cos(wd * t) + (-sigma * b - wd * a) * std::sin(wd * t));
  return {x, v};
}

}  // namespace rcdpr::test
