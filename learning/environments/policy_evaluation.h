#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/common/training_reports.h"
#include "learning/environments/environment.h"

namespace rcdpr::learning {

// A deterministic policy as the trainers evaluate it: the action (action_size, in the environment's
// units) for an observation (observation_size), both in single precision as actors take them.
using PolicyFunction = std::function<void(const Eigen::VectorXf& observation, Eigen::VectorXf* action)>;

// The held-out evaluation both trainers run (OffPolicyTrainer, DaggerTrainer): one episode of
// `environment` per seed, driven by `policy`; each episode's undiscounted return and its return
// discounted by `discount` from the first step, and their means (0 without seeds). env_steps and
// episodes_completed are the caller's to fill. A non-finite observation or reward throws
// std::runtime_error "<caller>: non-finite observation or reward in the evaluation episode with seed
// <seed><context>".
EvaluationReport EvaluatePolicy(Environment* environment, const std::vector<uint64_t>& seeds, double discount,
                                const PolicyFunction& policy, const std::string& caller, const std::string& context);

}  // namespace rcdpr::learning
