#pragma once

#include <string>

#include <Eigen/Core>

#include "cdpr/controllers/tension_distribution.h"
#include "cdpr/model/cdpr_model.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// What a model-based tension law sees at a control step: the reference and the measured platform.
struct TrackingSample {
  Eigen::Vector3d desired_pose;
  Eigen::Vector3d desired_velocity;
  Eigen::Vector3d desired_acceleration;
  Eigen::Vector3d pose;
  Eigen::Vector3d velocity;
};

// The frame of the model-based tension blocks (computed torque, the tracking LQR): every control
// period it samples the reference and the measured platform, asks the derived law for the wrench
// w (CalcWrench), and turns it into tensions by TensionDistribution on P(x, l_s'), held until the
// next period. Ports: inputs "desired_pose", "desired_velocity", "desired_acceleration",
// "measured_pose", "measured_velocity" (3 each), "realized_sliders" (4); output "tension_command"
// (4, N, no feedthrough). State: discrete group 0 = [tensions (4), count of control steps whose
// wrench had no feasible tensions, then the law's memory (law_state_size entries, e.g. an
// integral)]. A law with memory proposes its next memory with each wrench; the proposal is kept
// only when the wrench's tensions are feasible (conditional integration: no wind-up while the
// cables saturate).
class WrenchTensionController : public systems::LeafSystem {
 public:
  // Control steps so far whose wrench could not be met within the tension limits.
  long num_infeasible_steps(const systems::Context& context) const;

 protected:
  // `law_state_size`: entries of memory the law keeps (0 for a static law, at most
  // kMaxLawStateSize), starting at 0.
  WrenchTensionController(const std::string& name, const CdprModel& model, double control_period_s,
                          int law_state_size = 0);

  static constexpr int kMaxLawStateSize = 16;

  const CdprModel& model() const { return model_; }

 private:
  // The wrench [f_x, f_y, m_phi] the law commands for this sample (a static law overrides this).
  virtual Eigen::Vector3d CalcWrench(const TrackingSample& sample) const;
  // A law with memory overrides this instead: the wrench from the sample and the memory as it
  // stands (`law_state`), and the memory it proposes for the next step (`next_law_state`).
  virtual Eigen::Vector3d CalcWrench(const TrackingSample& sample, const Eigen::Ref<const Eigen::VectorXd>& law_state,
                                     Eigen::Ref<Eigen::VectorXd> next_law_state) const;

  void Update(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> state) const;

  CdprModel model_;
  TensionDistribution distribution_;
  int law_state_size_;
};

}  // namespace rcdpr::cdpr
