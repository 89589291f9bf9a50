#pragma once

#include <functional>
#include <string>

#include "systems/framework/periodic_event.h"

namespace rcdpr::systems {

class Context;

// Which sign changes of a witness value w trigger its event, as in Drake: over an interval
// [t0, t1], positive-going triggers when w(t0) < 0 and w(t1) >= 0, negative-going when w(t0) > 0
// and w(t1) <= 0, crosses-zero on either.
enum class WitnessDirection { kPositiveGoing, kNegativeGoing, kCrossesZero };

// Whether a witness that went from `value_at_start` to `value_at_end` triggers (the rule above).
bool WitnessTriggers(WitnessDirection direction, double value_at_start, double value_at_end);

// A zero-crossing event of a LeafSystem: `calc` is a function of the system's context (time,
// state, inputs) whose sign change, in `direction`, is an event the Simulator locates in time
// (CVODE's root finding, or bisection) and ends a step at, just after the crossing, where the
// witness has its new sign. The action is a publish, or a discrete update of one state group:
// exactly one of `publish` and `update` is set (LeafSystem::DeclareWitnessFunction checks it).
struct WitnessFunction {
  using Calc = std::function<double(const Context&)>;

  std::string name;
  WitnessDirection direction;
  Calc calc;
  PublishCallback publish;
  int group = -1;  // the group `update` writes
  DiscreteUpdateCallback update;
};

// A discrete update that Simulator::Initialize runs, once, before its publishes: lets a block set
// a state group from the start time (and the rest of the initial context).
struct InitializationDiscreteUpdate {
  int group;
  DiscreteUpdateCallback update;
};

}  // namespace rcdpr::systems
