#pragma once

#include <string>
#include <vector>

#include "cdpr/learning/observation.h"
#include "cdpr/learning/observation_input_block.h"
#include "cdpr/model/cdpr_model.h"
#include "learning/networks/actor_policy.h"

namespace rcdpr::cdpr {

// A trained actor as a controller block (docs/adding_an_agent.md, "Policy files and deployment"): every control period
// it forms the observation its policy was trained on (eq. (7), or with the feed-forward: metadata "observation") from
// its inputs, normalised with the scaling stored in the policy, evaluates the actor (no allocation) and holds the
// action. The action is split over named outputs, e.g. an end-to-end policy's first
// four entries to "slider_command" and the last four to "tension_command". Ports: inputs "measured_pose",
// "measured_velocity", "desired_pose", "desired_velocity" (3 each), "realized_tensions", "realized_sliders" (4 each),
// and "desired_acceleration" (3) for the feed-forward variant, the closed-loop signals of those names
// (ObservationInputBlock); one output per ActionOutput, named by it (no
// feedthrough): for the agents of Table I, cdpr::ActionOutputsOf gives "slider_command" and/or "tension_command".
// State: discrete group 0, the held action (initially the middle of the action box); scratch
// 0, the policy with its inference workspace.
class PolicyBlock final : public ObservationInputBlock {
 public:
  struct ActionOutput {
    std::string name;
    int first;  // index of the first action entry
    int size;
  };

  // Throws std::invalid_argument when the outputs do not tile the action or the policy's
  // observation size or scaling metadata do not fit eq. (7).
  PolicyBlock(const learning::ActorPolicy& policy, const CdprModel& model, const std::vector<ActionOutput>& outputs,
              double control_period_s, std::string name = "policy");

  // The observation a policy file carries: its variant (metadata string "observation", "eq7" when
  // absent) and scaling (metadata vectors "observation_offset" and "observation_scale"), and how
  // to store them.
  static ObservationScaling ScalingOf(const learning::ActorPolicy& policy);
  static void StoreScaling(const ObservationScaling& scaling, learning::CheckpointMetadata* metadata);
  // Loads a policy file for a slot of `action_size` actions: ActorPolicy::Load, failing with "wrong
  // shape" unless its observation size is that of the observation it records (22 for eq. (7)).
  static learning::ActorPolicy LoadPolicy(const std::string& path, int action_size);

 private:
  struct Workspace {
    learning::ActorPolicy policy;
    Eigen::VectorXd observation;
    Eigen::VectorXd action;
  };

  PolicyBlock(const learning::ActorPolicy& policy, ObservationScaling scaling, const CdprModel& model,
              const std::vector<ActionOutput>& outputs, double control_period_s, std::string name);
  void Act(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> held_action) const;

  CdprModel model_;
  ObservationScaling scaling_;
};

}  // namespace rcdpr::cdpr
