#pragma once

#include <string>

#include <Eigen/Core>

#include "learning/common/action_bounds.h"
#include "learning/common/checkpoint.h"
#include "learning/networks/mlp.h"

namespace rcdpr::learning {

// A trained deterministic policy a = center + half_range * tanh-actor(s), for deployment: what a
// controller block (PolicyBlock) evaluates once per control period. Holds a copy of the actor
// network, the action bounds and free metadata (e.g. the agent name and the observation scaling
// the environment applied during training, which the caller must apply in the same way).
//
// Saved as a small policy file (checkpoint.h format, kind kPolicy: observation size, bounds,
// actor shape and parameters, metadata; about 18 kB for a 64-64 actor). CalcAction allocates
// nothing; the const overload with a caller-owned workspace may run concurrently on many threads.
class ActorPolicy {
 public:
  // `actor` must end in a tanh layer with as many outputs as `action_bounds` has dimensions.
  ActorPolicy(Mlp actor, ActionBounds action_bounds, CheckpointMetadata metadata = {});

  // Reads a policy file written by Save; throws std::runtime_error naming the file and the problem.
  static ActorPolicy Load(const std::string& path);
  // The same, failing with "wrong shape" unless the policy maps `observation_size` observations to
  // `action_size` actions.
  static ActorPolicy Load(const std::string& path, int observation_size, int action_size);
  // Writes the policy file atomically.
  void Save(const std::string& path) const;

  int observation_size() const { return actor_.input_size(); }
  int action_size() const { return actor_.output_size(); }
  const Mlp& actor() const { return actor_; }
  const ActionBounds& action_bounds() const { return action_bounds_; }
  const CheckpointMetadata& metadata() const { return metadata_; }

  // The action for one observation, using the policy's own workspace.
  void CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action);
  // The same in double precision (converted through preallocated float buffers).
  void CalcAction(const Eigen::Ref<const Eigen::VectorXd>& observation, Eigen::Ref<Eigen::VectorXd> action);
  // The same with a caller-owned workspace (Mlp::Workspace(actor(), 1)), for concurrent use.
  void CalcAction(const Eigen::Ref<const Eigen::VectorXf>& observation, Eigen::Ref<Eigen::VectorXf> action,
                  Mlp::Workspace* workspace) const;

 private:
  Mlp actor_;
  ActionBounds action_bounds_;
  CheckpointMetadata metadata_;
  Mlp::Workspace workspace_;
  Eigen::VectorXf observation_float_;
  Eigen::VectorXf action_float_;
};

}  // namespace rcdpr::learning
