#include "experiments/config/domain_randomization.h"

#include <cmath>
#include <set>

#include "systems/framework/random_generator.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

// The stream of the draws: apart from the reference's and the noise's of the same episode seed.
constexpr std::uint64_t kDrawStream = 0x726f626f74647261ULL;  // "robotdra"

bool IsDelayField(const std::string& field) { return field == "actuator_delay_s" || field == "measurement_delay_s"; }

// `value` set on field `field` of `d` (offset sizes along `directions`), delays rounded to periods.
void SetField(cdpr::RobotDeviations* d, const std::string& field, double value, double dynamics_period_s,
              const std::array<Eigen::Vector2d, cdpr::kNumCables>& directions) {
  if (IsDelayField(field)) value = dynamics_period_s * std::round(value / dynamics_period_s);
  cdpr::SetVariedDeviation(d, field, value, directions);
}

}  // namespace

DomainRandomization ReadDomainRandomization(const systems::ConfigNode& learning) {
  DomainRandomization randomization;
  if (!learning.Has("domain_randomization")) return randomization;
  const systems::ConfigNode node = learning.GetMap("domain_randomization");
  for (const std::string& field : node.Keys()) {
    if (!cdpr::IsVariedDeviation(field)) {
      node.Fail(field, "a field of true_robot (" + cdpr::VariedDeviationNames() + ") with its range [low, high]");
    }
    const std::vector<double> range = node.GetDoubles(field, 2);
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1])) {
      node.Fail(field, "a range [low, high] of finite numbers with low <= high");
    }
    randomization.ranges.push_back({field, range[0], range[1]});
  }
  node.RejectUnreadFields();
  return randomization;
}

cdpr::RobotDeviations DrawDeviations(const DomainRandomization& randomization, const cdpr::RobotDeviations& base,
                                     double dynamics_period_s, std::uint64_t episode_seed) {
  systems::RandomGenerator generator(systems::RandomGenerator::DeriveSeed(episode_seed, kDrawStream));
  cdpr::RobotDeviations d = base;
  for (const DeviationRange& range : randomization.ranges) {
    const double value = generator.Uniform(range.low, range.high);
    const auto directions = cdpr::IsOffsetSize(range.field) ? cdpr::DrawCableDirections(&generator)
                                                            : std::array<Eigen::Vector2d, cdpr::kNumCables>{};
    SetField(&d, range.field, value, dynamics_period_s, directions);
  }
  return d;
}

std::string FindRandomizationProblem(const cdpr::CdprConfig& config, const DomainRandomization& randomization) {
  const std::size_t count = randomization.ranges.size();
  if (count > 16) return "at most 16 randomised fields (their corners are checked one by one)";
  // Offsets at their largest size along each axis direction (a bound per coordinate is checked).
  std::array<Eigen::Vector2d, cdpr::kNumCables> diagonal;
  diagonal.fill(Eigen::Vector2d(1.0, 1.0));
  for (std::size_t corner = 0; corner < (std::size_t{1} << count); ++corner) {
    cdpr::CdprConfig truth = config;
    std::string where;
    for (std::size_t k = 0; k < count; ++k) {
      const DeviationRange& range = randomization.ranges[k];
      const double value = (corner >> k & 1) != 0 ? range.high : range.low;
      SetField(&truth.true_robot, range.field, value, config.simulation.dynamics_period_s, diagonal);
      where += (where.empty() ? "" : ", ") + range.field + " = " + systems::FormatShortest(value);
    }
    const std::string problem = cdpr::FindTrueRobotProblem(truth);
    if (!problem.empty()) return "ranges whose every draw is a valid true robot, but at " + where + ": " + problem;
  }
  // A range from 0 also draws values as small as one likes, where a field can have a bound no
  // corner shows (an actuator lag under RK4: FindActuatorLagProblem).
  for (const DeviationRange& range : randomization.ranges) {
    if (range.low != 0.0 || !(range.high > 0.0)) continue;
    cdpr::CdprConfig truth = config;
    SetField(&truth.true_robot, range.field, 1e-12, config.simulation.dynamics_period_s, diagonal);
    if (const std::string problem = cdpr::FindTrueRobotProblem(truth); !problem.empty()) {
      return "ranges whose every draw is a valid true robot, but " + range.field + " draws from 0 up: " + problem;
    }
  }
  return "";
}

std::string FormatDomainRandomization(const DomainRandomization& randomization) {
  std::string text;
  for (const DeviationRange& range : randomization.ranges) {
    text += range.field + "=" + systems::FormatShortest(range.low) + "," + systems::FormatShortest(range.high) + "\n";
  }
  return text;
}

}  // namespace rcdpr::experiments
