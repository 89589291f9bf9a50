#pragma once

#include <memory>
#include <string>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"
#include "learning/environments/environment.h"

namespace rcdpr::experiments {

// An agent's learning environment (MakeAgentEnvironment) whose simulated robot is drawn anew at
// every reset, from config.learning.domain_randomization (DrawDeviations for the episode's seed, on
// top of config.cdpr.true_robot): the environment is rebuilt on the drawn robot and reset with the
// same seed, so a seed gives the same robot and the same episode. The controllers' model, the
// observation (of `observation`'s variant) and the action bounds stay nominal. Its tracking
// statistics continue across the rebuilt environments as one environment's would.
class RandomizedAgentEnvironment final : public learning::Environment {
 public:
  RandomizedAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent, const std::string& slider_policy,
                             cdpr::ObservationVariant observation = cdpr::ObservationVariant::kEq7);

  std::shared_ptr<const cdpr::EpisodeTracking> tracking() const { return tracking_; }
  // The robot of the current (or last) episode.
  const cdpr::RobotDeviations& robot() const { return robot_; }

 private:
  // `nominal`: the environment on the configuration's own robot, for the bounds.
  RandomizedAgentEnvironment(const ExperimentConfig& config, cdpr::Agent agent, std::string slider_policy,
                             cdpr::ObservationVariant observation, cdpr::CdprEnvironment nominal);
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override;
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, learning::StepResult* result) override;
  // The inner environment's episode statistics, with the lifetime sums of the ones before it.
  void CopyTracking();

  ExperimentConfig config_;
  cdpr::Agent agent_;
  std::string slider_policy_;
  cdpr::ObservationVariant observation_;
  cdpr::CdprEnvironment inner_;
  cdpr::RobotDeviations robot_;
  std::shared_ptr<cdpr::EpisodeTracking> tracking_ = std::make_shared<cdpr::EpisodeTracking>();
  cdpr::EpisodeTracking before_;  // the lifetime sums of the environments before inner_
};

// The environment an agent trains (or is evaluated) in: RandomizedAgentEnvironment when the
// configuration randomises the robot, else MakeAgentEnvironment's; both observe `observation`.
struct AgentEnvironment {
  std::unique_ptr<learning::Environment> env;
  std::shared_ptr<const cdpr::EpisodeTracking> tracking;
};
AgentEnvironment MakeTrainingEnvironment(const ExperimentConfig& config, cdpr::Agent agent,
                                         const std::string& slider_policy,
                                         cdpr::ObservationVariant observation = cdpr::ObservationVariant::kEq7);

}  // namespace rcdpr::experiments
