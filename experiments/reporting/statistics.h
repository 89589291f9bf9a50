#pragma once

#include <vector>

namespace rcdpr::experiments {

// The 97.5% quantile of Student's t distribution with `degrees_of_freedom` (>= 1): the factor of a
// two-sided 95% confidence interval of a mean, t * s / sqrt(n) with n - 1 degrees of freedom.
// Exact to the printed digits of the standard tables for 1-30 degrees of freedom, then the
// Cornish-Fisher expansion (error below 1e-4 from 31 on).
double StudentT975(int degrees_of_freedom);

// The mean of samples with its 95% confidence interval (a t interval; needs n >= 2 for an
// interval, else half_width is 0) and the sample standard deviation.
struct MeanInterval {
  double mean = 0.0;
  double sd = 0.0;
  double half_width = 0.0;  // the interval is mean +- half_width
  int n = 0;
  double low() const { return mean - half_width; }
  double high() const { return mean + half_width; }
};
MeanInterval CalcMeanInterval(const std::vector<double>& samples);

}  // namespace rcdpr::experiments
