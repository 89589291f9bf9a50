#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace rcdpr::learning {

// What one Environment::Step returns. `terminated`: the MDP reached a terminal state (the TD3
// target does not bootstrap from it). `truncated`: the episode was cut for another reason, e.g. a
// time limit or the end of a reference trajectory (the target still bootstraps). Either ends the
// episode.
struct StepResult {
  Eigen::VectorXd observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

// A Markov decision process with a continuous box action space, seen by the training loop
// (OffPolicyTrainer) the way Gym sees an env: Reset(seed) starts an episode, Step(action) advances one
// decision step. Framework-free: a simulated block diagram (DiagramEnv) and a hand-written plant
// (PendulumEnv) implement it alike.
//
// Subclasses implement DoReset and DoStep; the public Reset and Step check sizes and the episode
// protocol (no Step before Reset or after the episode ended) and return references to results
// held here, so stepping allocates nothing. Values are double; the learning code converts.
class Environment {
 public:
  virtual ~Environment() = default;

  int observation_size() const { return observation_size_; }
  int action_size() const { return static_cast<int>(action_low_.size()); }
  const Eigen::VectorXd& action_low() const { return action_low_; }
  const Eigen::VectorXd& action_high() const { return action_high_; }

  // Starts an episode; the same seed gives the same episode. Returns the first observation, valid
  // until the next Reset.
  const Eigen::VectorXd& Reset(uint64_t seed);
  // Applies `action` (action_size(); the environment clips or rejects actions outside the bounds)
  // for one step. The result is valid until the next Step or Reset.
  const StepResult& Step(const Eigen::Ref<const Eigen::VectorXd>& action);

 protected:
  // Requires observation_size > 0 and finite bounds with low < high.
  Environment(int observation_size, const Eigen::VectorXd& action_low, const Eigen::VectorXd& action_high);

  // Sets the state from `seed` and writes the first observation (observation_size()).
  virtual void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) = 0;
  // Advances one step; result->observation is presized to observation_size().
  virtual void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) = 0;

 private:
  int observation_size_;
  Eigen::VectorXd action_low_;
  Eigen::VectorXd action_high_;
  Eigen::VectorXd reset_observation_;
  StepResult step_result_;
  bool episode_running_ = false;
};

}  // namespace rcdpr::learning
