#include "learning/environments/environment.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::learning {

Environment::Environment(int observation_size, const Eigen::VectorXd& action_low, const Eigen::VectorXd& action_high)
    : observation_size_(observation_size), action_low_(action_low), action_high_(action_high) {
  if (observation_size <= 0) {
    throw std::invalid_argument("Environment::Environment: observation size must be positive (got " +
                                std::to_string(observation_size) + ")");
  }
  if (action_low.size() == 0 || action_low.size() != action_high.size()) {
    throw std::invalid_argument("Environment::Environment: action bounds must be non-empty and of equal size (got " +
                                std::to_string(action_low.size()) + " and " + std::to_string(action_high.size()) + ")");
  }
  for (Eigen::Index i = 0; i < action_low.size(); ++i) {
    if (!std::isfinite(action_low[i]) || !std::isfinite(action_high[i]) || !(action_low[i] < action_high[i])) {
      throw std::invalid_argument("Environment::Environment: action dimension " + std::to_string(i) +
                                  " needs finite low < high (got low " + std::to_string(action_low[i]) + ", high " +
                                  std::to_string(action_high[i]) + ")");
    }
  }
  reset_observation_ = Eigen::VectorXd::Zero(observation_size);
  step_result_.observation = Eigen::VectorXd::Zero(observation_size);
}

const Eigen::VectorXd& Environment::Reset(uint64_t seed) {
  DoReset(seed, reset_observation_);
  episode_running_ = true;
  return reset_observation_;
}

const StepResult& Environment::Step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (!episode_running_) {
    throw std::logic_error(
        "Environment::Step: no episode is running (call Reset first, and again after an episode "
        "terminated or was truncated)");
  }
  if (action.size() != action_size()) {
    throw std::invalid_argument("Environment::Step: action has size " + std::to_string(action.size()) + " (expected " +
                                std::to_string(action_size()) + ")");
  }
  // A non-finite action would poison the episode's state (an integrator error now, every later
  // step after it): refused before it reaches the environment, which stays as it was.
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument("Environment::Step: action entry " + std::to_string(i) + " is " +
                                  std::to_string(action[i]) + " (expected finite numbers)");
    }
  }
  step_result_.reward = 0.0;
  step_result_.terminated = false;
  step_result_.truncated = false;
  DoStep(action, &step_result_);
  if (step_result_.observation.size() != observation_size_) {
    throw std::logic_error("Environment::Step: DoStep resized the observation to " +
                           std::to_string(step_result_.observation.size()) + " (expected " +
                           std::to_string(observation_size_) + ")");
  }
  if (step_result_.terminated || step_result_.truncated) episode_running_ = false;
  return step_result_;
}

}  // namespace rcdpr::learning
