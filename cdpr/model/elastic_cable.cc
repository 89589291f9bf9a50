#include "cdpr/model/elastic_cable.h"

#include <algorithm>
#include <cmath>

namespace rcdpr::cdpr {

double ElasticCableTension(const ElasticCables& cables, double length_m, double rest_length_m,
                           double length_rate_m_per_s, double rest_length_rate_m_per_s) {
  const double stiffness = cables.axial_stiffness_n / rest_length_m;
  return std::max(0.0, stiffness * (length_m - rest_length_m) +
                           cables.damping_n_s_per_m * (length_rate_m_per_s - rest_length_rate_m_per_s));
}

double WinchAcceleration(const ElasticCables& cables, double tension_n, double commanded_n,
                         double rest_length_rate_m_per_s) {
  return (tension_n - commanded_n - cables.winch_damping_n_s_per_m * rest_length_rate_m_per_s) / cables.winch_mass_kg;
}

double FastestCableFrequency(const ElasticCables& cables, double platform_mass_kg, double shortest_length_m) {
  return std::sqrt(cables.axial_stiffness_n / (shortest_length_m * std::min(cables.winch_mass_kg, platform_mass_kg)));
}

double RestLengthFor(const ElasticCables& cables, double length_m, double tension_n) {
  return cables.axial_stiffness_n * length_m / (cables.axial_stiffness_n + tension_n);
}

}  // namespace rcdpr::cdpr
