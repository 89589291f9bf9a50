#pragma once

#include <vector>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/witness_function.h"

namespace rcdpr::systems {

// One witness function of a simulation: the witness, with the context of the leaf system that
// declared it (a subcontext of the simulated root context).
struct ContextWitness {
  Context* leaf;
  const WitnessFunction* witness;
};

// Finds where the witnesses of a simulation trigger within one interval [t0, t1]: evaluates them
// at both ends, tells whether any triggered (WitnessTriggers), and if so narrows the interval by
// bisection to a bracket at most a tolerance wide. The search ends at the bracket's right end,
// where the triggered witnesses have their new sign, so that the event's action sees the crossing
// as happened. RungeKutta4Integrator uses it (the state at a time inside its step is one RK4 step
// from the step's start), and so does the Simulator for a system without continuous state (the
// time alone). Allocates only in SetWitnesses.
class WitnessSearch {
 public:
  void SetWitnesses(std::vector<ContextWitness> witnesses);
  const std::vector<ContextWitness>& witnesses() const { return witnesses_; }
  bool empty() const { return witnesses_.empty(); }

  // Every witness's value in its context, as it is now, into `values` (sized: one per witness);
  // throws std::runtime_error naming the witness and the time when a value is not finite.
  void Evaluate(Eigen::Ref<Eigen::VectorXd> values) const;
  // The values at the interval's start (the contexts as they are now).
  void EvaluateStart() { Evaluate(start_values_); }
  // The values at the interval's end (the contexts as they are now); true when a witness triggered.
  bool EvaluateEnd();
  // The end of this interval becomes the start of the next.
  void EndBecomesStart() { start_values_.swap(end_values_); }

  // After EvaluateEnd found a trigger over [start_s, end_s]: bisects until the bracket is at most
  // `tolerance_s` wide (or cannot be split in doubles), and returns its right end, where it leaves
  // the contexts. `move_to(t)` must put the contexts at time t (state included).
  template <class MoveTo>
  double Bisect(double start_s, double end_s, double tolerance_s, MoveTo&& move_to);
  // The witnesses (indices into witnesses()) that triggered over the final bracket of Bisect.
  const std::vector<int>& triggered() const { return triggered_; }

 private:
  bool AnyTriggered(const Eigen::VectorXd& start, const Eigen::VectorXd& end) const;

  std::vector<ContextWitness> witnesses_;
  Eigen::VectorXd start_values_, end_values_, middle_values_;
  std::vector<int> triggered_;
};

template <class MoveTo>
double WitnessSearch::Bisect(double start_s, double end_s, double tolerance_s, MoveTo&& move_to) {
  double low_s = start_s, high_s = end_s;
  while (high_s - low_s > tolerance_s) {
    const double middle_s = 0.5 * (low_s + high_s);
    if (!(middle_s > low_s && middle_s < high_s)) break;
    move_to(middle_s);
    Evaluate(middle_values_);
    if (AnyTriggered(start_values_, middle_values_)) {
      high_s = middle_s;
      end_values_.swap(middle_values_);
    } else {
      low_s = middle_s;
      start_values_.swap(middle_values_);
    }
  }
  move_to(high_s);
  triggered_.clear();
  for (int i = 0; i < static_cast<int>(witnesses_.size()); ++i) {
    if (WitnessTriggers(witnesses_[i].witness->direction, start_values_[i], end_values_[i])) triggered_.push_back(i);
  }
  return high_s;
}

}  // namespace rcdpr::systems
