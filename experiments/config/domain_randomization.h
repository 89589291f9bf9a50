#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cdpr/config/cdpr_config.h"
#include "cdpr/model/robot_deviations.h"
#include "systems/config/config_file.h"

namespace rcdpr::experiments {

// Domain randomisation in training: per episode the simulated robot is drawn anew, each listed field
// of true_robot uniform in [low, high], on top of the configuration's own true robot. The fields
// are those of cdpr::DeviationFields (delays are rounded to whole dynamics periods) and the offset
// sizes "rail_offset_m" and "attachment_offset_m" (each cable moved by a size drawn in [low, high],
// in a direction uniform in angle). The draws come from the episode's seed alone
// (DrawDeviations), so a training is as reproducible, and resumable, as without them.
struct DeviationRange {
  std::string field;
  double low = 0.0;
  double high = 0.0;
};
struct DomainRandomization {
  std::vector<DeviationRange> ranges;  // in the configuration's order; empty: no randomisation
  bool Enabled() const { return !ranges.empty(); }
};

// The optional subsection "domain_randomization" of `learning` ({field: [low, high], ...});
// throws systems::ConfigError for an unknown field, a range that is not two finite numbers with
// low <= high, or a field given twice.
DomainRandomization ReadDomainRandomization(const systems::ConfigNode& learning);

// The true robot of the episode seeded `episode_seed`: `base` with every field of `randomization`
// drawn (systems::RandomGenerator on a stream of its own derived from the seed).
cdpr::RobotDeviations DrawDeviations(const DomainRandomization& randomization, const cdpr::RobotDeviations& base,
                                     double dynamics_period_s, std::uint64_t episode_seed);

// The first problem of `randomization` for the robot of `config` (empty: none): every corner of
// the ranges' box (each field at its low or its high) must be a valid true robot that the
// configured integrator can simulate (cdpr::FindDeviationProblems, cdpr::FindIntegratorProblem),
// and so, since the problems are bounds on single fields, every draw inside it; and every range
// from 0 at a vanishing value too (a lag under RK4 has a bound above 0: cdpr::FindActuatorLagProblem).
std::string FindRandomizationProblem(const cdpr::CdprConfig& config, const DomainRandomization& randomization);

// "field=low,high" lines: what policy files and training records keep of the ranges.
std::string FormatDomainRandomization(const DomainRandomization& randomization);

}  // namespace rcdpr::experiments
