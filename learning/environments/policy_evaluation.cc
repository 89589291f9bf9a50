#include "learning/environments/policy_evaluation.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::learning {

EvaluationReport EvaluatePolicy(Environment* environment, const std::vector<uint64_t>& seeds, double discount,
                                const PolicyFunction& policy, const std::string& caller, const std::string& context) {
  EvaluationReport report;
  Eigen::VectorXf observation(environment->observation_size());
  Eigen::VectorXf action(environment->action_size());
  Eigen::VectorXd action_double(environment->action_size());
  for (uint64_t seed : seeds) {
    observation = environment->Reset(seed).cast<float>();
    double episode_return = 0.0, discounted_return = 0.0, weight = 1.0;
    while (true) {
      policy(observation, &action);
      action_double = action.cast<double>();
      const StepResult& step = environment->Step(action_double);
      if (!step.observation.allFinite() || !std::isfinite(step.reward)) {
        throw std::runtime_error(caller + ": non-finite observation or reward in the evaluation episode with seed " +
                                 std::to_string(seed) + context);
      }
      episode_return += step.reward;
      discounted_return += weight * step.reward;
      weight *= discount;
      observation = step.observation.cast<float>();
      if (step.terminated || step.truncated) break;
    }
    report.returns.push_back(episode_return);
    report.discounted_returns.push_back(discounted_return);
    report.mean_return += episode_return;
    report.mean_discounted_return += discounted_return;
  }
  if (!report.returns.empty()) {
    report.mean_return /= static_cast<double>(report.returns.size());
    report.mean_discounted_return /= static_cast<double>(report.returns.size());
  }
  return report;
}

}  // namespace rcdpr::learning
