#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cdpr/model/robot_deviations.h"
#include "experiments/config/experiment_config.h"

namespace rcdpr::experiments {

// One axis of a robustness study: how the simulated robot differs from the nominal one that the
// controllers believe, at a list of levels. Either
//  - a field axis: one field of the configuration's "true_robot" section (cdpr::DeviationFields)
//    set to each level, or the size of the per-cable offsets ("rail_offset_m",
//    "attachment_offset_m"): every cable's rail origin (attachment point) moved by the level, in m,
//    in a direction drawn per cable and reference (OffsetDirections); on top of `base`, the
//    configuration's own true robot with the axis's "true_robot" fields (e.g. a winch for the cable
//    stiffness), or
//  - a scenario: levels 0 (the configuration's own true robot) and 1 (`base`: that robot with the
//    scenario's "true_robot" fields), a combined "realistic robot".
struct RobustnessAxis {
  std::string name;            // the field, or the scenario's name
  std::string field;           // empty for a scenario
  std::vector<double> levels;  // in the order the study gives them (and its figures show them)
  cdpr::RobotDeviations base;
  bool IsScenario() const { return field.empty(); }
};

struct RobustnessStudy {
  std::string source;  // the file it was read from
  std::vector<RobustnessAxis> axes;
};

// Reads a study file: "axes", a list of {field, levels, true_robot (optional)}, and "scenarios",
// a list of {name, true_robot}; at least one of the two. Every level of every axis must give a valid
// true robot for `config` (cdpr::FindDeviationProblems, and an integrator that can simulate it:
// cdpr::FindIntegratorProblem); otherwise, and for unknown fields, names that repeat, an empty or
// list of levels with repeats, throws systems::ConfigError naming the file, line, field and level.
RobustnessStudy ReadRobustnessStudy(const std::string& path, const ExperimentConfig& config);

// Unit directions, one per cable, drawn for reference `reference_seed` and `axis_name` (the same on
// every machine and rank: a splitmix64 hash, not a library distribution).
std::array<Eigen::Vector2d, cdpr::kNumCables> OffsetDirections(std::uint64_t reference_seed,
                                                               const std::string& axis_name);

// `config` with the true robot of `axis` at its level `level` for the reference `reference_seed`.
// Throws std::invalid_argument naming the axis, the level and the reference when that robot is not
// valid (an offset in the drawn directions can be where a bound is).
ExperimentConfig ConfigAtLevel(const ExperimentConfig& config, const RobustnessAxis& axis, std::size_t level,
                               std::uint64_t reference_seed);

}  // namespace rcdpr::experiments
