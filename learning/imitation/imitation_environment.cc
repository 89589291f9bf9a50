#include "learning/imitation/imitation_environment.h"

#include <stdexcept>
#include <string>

namespace rcdpr::learning {

DiagramImitationEnv::DiagramImitationEnv(DiagramEnv* environment)
    : environment_(environment),
      teacher_port_(&environment->diagram().GetOutputPort("teacher_action")),
      use_teacher_(Eigen::VectorXd::Zero(1)) {
  if (teacher_port_->size() != environment_->action_size()) {
    throw std::invalid_argument("DiagramImitationEnv: output port 'teacher_action' has size " +
                                std::to_string(teacher_port_->size()) + ", the action " +
                                std::to_string(environment_->action_size()));
  }
  environment_->FixInput("use_teacher", use_teacher_);
  step_.observation = Eigen::VectorXd::Zero(observation_size());
  step_.teacher_action = Eigen::VectorXd::Zero(action_size());
}

const Eigen::VectorXd& DiagramImitationEnv::Reset(uint64_t seed) { return environment_->Reset(seed); }

const ImitationStep& DiagramImitationEnv::Step(const Eigen::Ref<const Eigen::VectorXd>& action, bool teacher_acts) {
  if (use_teacher_[0] != (teacher_acts ? 1.0 : 0.0)) {
    use_teacher_[0] = teacher_acts ? 1.0 : 0.0;
    environment_->FixInput("use_teacher", use_teacher_);
  }
  const StepResult& result = environment_->Step(action);
  step_.observation = result.observation;
  step_.teacher_action = teacher_port_->Eval(environment_->context());
  step_.reward = result.reward;
  step_.terminated = result.terminated;
  step_.truncated = result.truncated;
  return step_;
}

}  // namespace rcdpr::learning
