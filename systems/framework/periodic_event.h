#pragma once

#include <functional>

#include <Eigen/Core>

namespace rcdpr::systems {

class AbstractValue;
class Context;

// The callback of a periodic discrete update: reads the (pre-update) context and writes the next
// value of one discrete state group into `next`, which holds the current value on entry.
using DiscreteUpdateCallback = std::function<void(const Context&, Eigen::Ref<Eigen::VectorXd> next)>;
// The callback of a periodic abstract update: reads the (pre-update) context and writes the next
// value of one abstract state into `next`, which holds the current value on entry.
using AbstractUpdateCallback = std::function<void(const Context&, AbstractValue* next)>;
// The callback of a publish event: observes the context (logging, printing); never changes state.
using PublishCallback = std::function<void(const Context&)>;

// A discrete update of one state group at times offset_s + k * period_s, k = 0, 1, ...
struct PeriodicDiscreteUpdate {
  double period_s;
  double offset_s;
  int group;
  DiscreteUpdateCallback update;
};

// An update of one abstract state at times offset_s + k * period_s.
struct PeriodicAbstractUpdate {
  double period_s;
  double offset_s;
  int index;
  AbstractUpdateCallback update;
};

// A publish event at times offset_s + k * period_s.
struct PeriodicPublish {
  double period_s;
  double offset_s;
  PublishCallback publish;
};

// The time of event k, offset + k * period rounded to a whole nanosecond: one instant has one
// double however it is reached (150 * 1 ms, 3 * 50 ms and 15 * 10 ms differ in their last bits
// otherwise), so that results do not depend on which events a diagram happens to have. The
// Simulator fires events at exactly these times.
double PeriodicEventTime(double offset_s, double period_s, long index);

// Whether two times are one instant for the Simulator (relative tolerance 1e-12, absolute below 1 s).
bool SameInstant(double a_s, double b_s);

}  // namespace rcdpr::systems
