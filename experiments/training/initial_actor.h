#pragma once

#include <string>

#include "cdpr/learning/cdpr_environment.h"
#include "experiments/config/experiment_config.h"
#include "learning/networks/actor_policy.h"
#include "learning/td3/td3_config.h"

namespace rcdpr::experiments {

// The actor a TD3 run starts from (rcdpr train --init-policy, fine-tuning), with the observation
// it was trained on: the run observes the same and trains a network of the same shape.
struct InitialActor {
  learning::ActorPolicy policy;
  cdpr::ObservationVariant observation = cdpr::ObservationVariant::kEq7;
};

// Loads the policy file `path` for a run of `agent` (a tension agent on `slider_policy`, empty for
// the priors) with `config`. Throws std::runtime_error naming the file unless its actor was
// trained as `agent` on this robot and control period (CheckActorFits), on the same slider
// source (the priors or a slider policy), with this configuration's observation scaling, as a
// tanh-output network whose hidden layers share one activation (what a TD3
// actor is).
InitialActor LoadInitialActor(const std::string& path, cdpr::Agent agent, const std::string& slider_policy,
                              const ExperimentConfig& config);

// `td3` with the hidden layers and activation of `actor`'s network.
learning::Td3Config WithActorShapeOf(const learning::Td3Config& td3, const learning::ActorPolicy& actor);

}  // namespace rcdpr::experiments
