#pragma once

#include <functional>

#include <Eigen/Core>

namespace rcdpr::systems {

class Context;

// The callback of a periodic discrete update: reads the (pre-update) context and writes the next
// value of one discrete state group into `next`, which holds the current value on entry.
using DiscreteUpdateCallback = std::function<void(const Context&, Eigen::Ref<Eigen::VectorXd> next)>;
// The callback of a publish event: observes the context (logging, printing); never changes state.
using PublishCallback = std::function<void(const Context&)>;

// A discrete update of one state group at times offset_s + k * period_s, k = 0, 1, ...
struct PeriodicDiscreteUpdate {
  double period_s;
  double offset_s;
  int group;
  DiscreteUpdateCallback update;
};

// A publish event at times offset_s + k * period_s.
struct PeriodicPublish {
  double period_s;
  double offset_s;
  PublishCallback publish;
};

}  // namespace rcdpr::systems
