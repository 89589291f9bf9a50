#include "experiments/training/randomized_environment.h"

#include "experiments/training/agent_environment.h"

namespace rcdpr::experiments {

RandomizedAgentEnvironment::RandomizedAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                                       const std::string& slider_policy,
                                                       cdpr::ObservationVariant observation)
    : RandomizedAgentEnvironment(config, agent, slider_policy, observation,
                                 MakeAgentEnvironment(config, agent, slider_policy, {observation, nullptr})) {}

RandomizedAgentEnvironment::RandomizedAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                                       std::string slider_policy, cdpr::ObservationVariant observation,
                                                       cdpr::CdprEnvironment nominal)
    : learning::Environment(nominal.env->observation_size(), nominal.env->action_low(), nominal.env->action_high()),
      config_(config),
      agent_(agent),
      slider_policy_(std::move(slider_policy)),
      observation_(observation),
      inner_(std::move(nominal)),
      robot_(config.cdpr.true_robot) {}

void RandomizedAgentEnvironment::DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) {
  {
    before_.lifetime_squared_error_sum_m2 += inner_.tracking->lifetime_squared_error_sum_m2;
    before_.lifetime_squared_orientation_error_sum_rad2 += inner_.tracking->lifetime_squared_orientation_error_sum_rad2;
    before_.lifetime_steps += inner_.tracking->lifetime_steps;
  }
  robot_ = DrawDeviations(config_.learning.domain_randomization, config_.cdpr.true_robot,
                          config_.cdpr.simulation.dynamics_period_s, seed);
  ExperimentConfig drawn = config_;
  drawn.cdpr.true_robot = robot_;
  inner_ = MakeAgentEnvironment(drawn, agent_, slider_policy_, {observation_, nullptr});
  observation = inner_.env->Reset(seed);
  CopyTracking();
}

void RandomizedAgentEnvironment::DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, learning::StepResult* result) {
  const learning::StepResult& step = inner_.env->Step(action);
  result->observation = step.observation;
  result->reward = step.reward;
  result->terminated = step.terminated;
  result->truncated = step.truncated;
  CopyTracking();
}

void RandomizedAgentEnvironment::CopyTracking() {
  *tracking_ = *inner_.tracking;
  tracking_->lifetime_squared_error_sum_m2 += before_.lifetime_squared_error_sum_m2;
  tracking_->lifetime_squared_orientation_error_sum_rad2 += before_.lifetime_squared_orientation_error_sum_rad2;
  tracking_->lifetime_steps += before_.lifetime_steps;
}

AgentEnvironment MakeTrainingEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                         const std::string& slider_policy, cdpr::ObservationVariant observation) {
  if (!config.learning.domain_randomization.Enabled()) {
    cdpr::CdprEnvironment environment = MakeAgentEnvironment(config, agent, slider_policy, {observation, nullptr});
    return {std::move(environment.env), environment.tracking};
  }
  auto environment = std::make_unique<RandomizedAgentEnvironment>(config, agent, slider_policy, observation);
  std::shared_ptr<const cdpr::EpisodeTracking> tracking = environment->tracking();
  return {std::move(environment), tracking};
}

}  // namespace rcdpr::experiments
