#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "learning/environments/diagram_env.h"

namespace rcdpr::learning {

// What one ImitationEnvironment::Step returns: the next observation, the teacher's action for the
// observation the step started from (its label), the step's reward (for the record; DAgger does not
// learn from it) and how the episode stands.
struct ImitationStep {
  Eigen::VectorXd observation;
  Eigen::VectorXd teacher_action;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

// An environment with a teacher beside the learner, as DAgger needs it: each step is driven either
// by the learner's action or by the teacher's own, and either way the teacher's action for the
// state the step started from is returned. Episodes are fully determined by Reset(seed) and the
// sequence of (action, teacher_acts).
class ImitationEnvironment {
 public:
  virtual ~ImitationEnvironment() = default;

  virtual int observation_size() const = 0;
  virtual const Eigen::VectorXd& action_low() const = 0;
  virtual const Eigen::VectorXd& action_high() const = 0;
  int action_size() const { return static_cast<int>(action_low().size()); }

  // Starts an episode; returns the first observation, valid until the next Reset.
  virtual const Eigen::VectorXd& Reset(uint64_t seed) = 0;
  // One step with `action` (clipped into the bounds) or, if `teacher_acts`, the teacher's action.
  virtual const ImitationStep& Step(const Eigen::Ref<const Eigen::VectorXd>& action, bool teacher_acts) = 0;
};

// A DiagramEnv whose diagram carries the teacher (e.g. cdpr::MakeCdprEnvironment with a teacher
// block): an input "use_teacher" (1; above 0.5 the teacher drives the step) and an output
// "teacher_action" (action_size) that holds, after a step, the teacher's action for the state the
// step started from. The DiagramEnv must outlive this.
class DiagramImitationEnv final : public ImitationEnvironment {
 public:
  // Throws std::invalid_argument naming the port when "use_teacher" or "teacher_action" is missing
  // or has the wrong size.
  explicit DiagramImitationEnv(DiagramEnv* environment);

  int observation_size() const override { return environment_->observation_size(); }
  const Eigen::VectorXd& action_low() const override { return environment_->action_low(); }
  const Eigen::VectorXd& action_high() const override { return environment_->action_high(); }
  const Eigen::VectorXd& Reset(uint64_t seed) override;
  const ImitationStep& Step(const Eigen::Ref<const Eigen::VectorXd>& action, bool teacher_acts) override;

 private:
  DiagramEnv* environment_;
  const systems::OutputPort* teacher_port_;
  Eigen::VectorXd use_teacher_;
  ImitationStep step_;
};

}  // namespace rcdpr::learning
