#include "experiments/reporting/statistics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::experiments {

double StudentT975(int degrees_of_freedom) {
  static const double kTable[30] = {12.70620, 4.30265, 3.18245, 2.77645, 2.57058, 2.44691, 2.36462, 2.30600,
                                    2.26216,  2.22814, 2.20099, 2.17881, 2.16037, 2.14479, 2.13145, 2.11991,
                                    2.10982,  2.10092, 2.09302, 2.08596, 2.07961, 2.07387, 2.06866, 2.06390,
                                    2.05954,  2.05553, 2.05183, 2.04841, 2.04523, 2.04227};
  if (degrees_of_freedom < 1) {
    throw std::invalid_argument("StudentT975: needs at least 1 degree of freedom, got " +
                                std::to_string(degrees_of_freedom));
  }
  if (degrees_of_freedom <= 30) return kTable[degrees_of_freedom - 1];
  // Cornish-Fisher expansion of the t quantile around the normal one.
  const double z = 1.959963984540054, v = degrees_of_freedom;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z, z9 = z7 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v) +
         (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / (92160 * v * v * v * v);
}

MeanInterval CalcMeanInterval(const std::vector<double>& samples) {
  MeanInterval result;
  result.n = static_cast<int>(samples.size());
  if (samples.empty()) return result;
  // Shifted by the first sample: equal samples give an SD of exactly 0 (the mean of three equal
  // doubles can differ from them in the last bit), and large offsets lose no precision.
  const double shift = samples.front();
  double sum = 0.0;
  for (double v : samples) sum += v - shift;
  const double shifted_mean = sum / result.n;
  result.mean = shift + shifted_mean;
  if (result.n < 2) return result;
  double squares = 0.0;
  for (double v : samples) squares += (v - shift - shifted_mean) * (v - shift - shifted_mean);
  result.sd = std::sqrt(squares / (result.n - 1));
  result.half_width = StudentT975(result.n - 1) * result.sd / std::sqrt(static_cast<double>(result.n));
  return result;
}

}  // namespace rcdpr::experiments
