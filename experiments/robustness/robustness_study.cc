#include "experiments/robustness/robustness_study.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "cdpr/config/cdpr_config.h"
#include "learning/common/checkpoint.h"
#include "systems/config/config_file.h"
#include "systems/framework/random_generator.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

// The true robot of `axis` at `level` with the offsets in `directions`; a scenario's level 0 is
// `own`, the configuration's true robot.
cdpr::RobotDeviations DeviationsAt(const RobustnessAxis& axis, double level,
                                   const std::array<Eigen::Vector2d, cdpr::kNumCables>& directions,
                                   const cdpr::RobotDeviations& own) {
  cdpr::RobotDeviations d = axis.base;
  if (axis.IsScenario()) return level == 0.0 ? own : d;
  cdpr::SetVariedDeviation(&d, axis.field, level, directions);
  return d;
}

// The first problem (empty: none) of `deviations` for `config`'s robot and integrator.
std::string ProblemOf(const ExperimentConfig& config, const cdpr::RobotDeviations& deviations) {
  cdpr::CdprConfig truth = config.cdpr;
  truth.true_robot = deviations;
  return cdpr::FindTrueRobotProblem(truth);
}

// Reads the axis's or scenario's own "true_robot" fields on top of `start` (checked as a whole: a
// field axis starts from its first level).
cdpr::RobotDeviations ReadBase(const systems::ConfigNode& node, const ExperimentConfig& config,
                               const cdpr::RobotDeviations& start) {
  if (!node.Has("true_robot")) return start;
  return cdpr::ReadRobotDeviations(node.GetMap("true_robot"), config.cdpr.robot, config.cdpr.simulation, start);
}

RobustnessAxis ReadFieldAxis(const systems::ConfigNode& node, const ExperimentConfig& config) {
  RobustnessAxis axis;
  axis.field = node.GetString("field");
  axis.name = axis.field;
  if (!cdpr::IsVariedDeviation(axis.field)) {
    node.Fail("field", "a field of true_robot (" + cdpr::VariedDeviationNames() + ")");
  }
  axis.levels = node.GetDoubles("levels");
  std::vector<double> sorted = axis.levels;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.empty() || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    node.Fail("levels", "a non-empty list of distinct levels");
  }
  cdpr::RobotDeviations start = config.cdpr.true_robot;
  if (!cdpr::IsOffsetSize(axis.field)) *cdpr::FindDeviationField(&start, axis.field) = axis.levels.front();
  if (node.Has("true_robot") && node.GetMap("true_robot").Has(axis.field)) {
    node.Fail("true_robot", "the robot the axis varies " + axis.field + " of, without " + axis.field + " itself");
  }
  axis.base = ReadBase(node, config, start);
  node.RejectUnreadFields();
  return axis;
}

RobustnessAxis ReadScenario(const systems::ConfigNode& node, const ExperimentConfig& config) {
  RobustnessAxis axis;
  axis.name = node.GetString("name");
  if (axis.name.empty() || axis.name.find_first_of(", \t\n") != std::string::npos) {
    node.Fail("name", "a name without spaces or commas");
  }
  if (!node.Has("true_robot")) node.Fail("true_robot", "the scenario's true_robot fields");
  axis.base = ReadBase(node, config, config.cdpr.true_robot);
  axis.levels = {0.0, 1.0};
  node.RejectUnreadFields();
  return axis;
}

}  // namespace

RobustnessStudy ReadRobustnessStudy(const std::string& path, const ExperimentConfig& config) {
  const systems::ConfigFile file = systems::ConfigFile::Load(path);
  const systems::ConfigNode section = file.Section("robustness");
  RobustnessStudy study;
  study.source = path;
  std::vector<std::pair<systems::ConfigNode, const char*>> where;  // each axis's node and its field to blame
  if (section.Has("axes")) {
    for (const systems::ConfigNode& node : section.GetMaps("axes")) {
      study.axes.push_back(ReadFieldAxis(node, config));
      where.emplace_back(node, "levels");
    }
  }
  if (section.Has("scenarios")) {
    for (const systems::ConfigNode& node : section.GetMaps("scenarios")) {
      study.axes.push_back(ReadScenario(node, config));
      where.emplace_back(node, "true_robot");
    }
  }
  if (study.axes.empty()) section.Fail("axes", "a list of axes, or a list of scenarios, or both");
  section.RejectUnreadFields();
  file.RejectUnreadSections();
  std::set<std::string> names;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const RobustnessAxis& axis = study.axes[a];
    if (!names.insert(axis.name).second) {
      where[a].first.Fail(axis.IsScenario() ? "name" : "field", "a name no other axis or scenario of the study has");
    }
    const auto directions = OffsetDirections(0, axis.name);
    for (double level : axis.levels) {
      const std::string problem = ProblemOf(config, DeviationsAt(axis, level, directions, config.cdpr.true_robot));
      if (!problem.empty()) {
        where[a].first.Fail(where[a].second, "levels that give a valid true robot, but at " +
                                                 systems::FormatShortest(level) + ": " + problem);
      }
    }
  }
  return study;
}

std::array<Eigen::Vector2d, cdpr::kNumCables> OffsetDirections(std::uint64_t reference_seed,
                                                               const std::string& axis_name) {
  systems::RandomGenerator generator(
      systems::RandomGenerator::DeriveSeed(reference_seed, learning::Fnv1a64(axis_name.data(), axis_name.size())));
  return cdpr::DrawCableDirections(&generator);
}

ExperimentConfig ConfigAtLevel(const ExperimentConfig& config, const RobustnessAxis& axis, std::size_t level,
                               std::uint64_t reference_seed) {
  ExperimentConfig at = config;
  at.cdpr.true_robot =
      DeviationsAt(axis, axis.levels.at(level), OffsetDirections(reference_seed, axis.name), config.cdpr.true_robot);
  const std::string problem = ProblemOf(config, at.cdpr.true_robot);
  if (!problem.empty()) {
    throw std::invalid_argument("robustness axis " + axis.name + " at " + systems::FormatShortest(axis.levels[level]) +
                                ", reference " + std::to_string(reference_seed) + ": " + problem);
  }
  return at;
}

}  // namespace rcdpr::experiments
