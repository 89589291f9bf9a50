#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cdpr/blocks/bezier_trajectory_source.h"
#include "cdpr/blocks/cdpr_plant.h"
#include "cdpr/blocks/measurement_noise.h"
#include "cdpr/blocks/slider_clamp.h"
#include "cdpr/config/cdpr_config.h"
#include "diagrams/diagram.h"
#include "systems/primitives/delay_line.h"
#include "systems/primitives/vector_log_sink.h"

namespace rcdpr::cdpr {

// The two swappable controller blocks of the closed loop (docs/architecture.md, "A simulation").
//  - The slider block outputs "slider_command" (4, m), the tension block "tension_command"
//    (4, N); a block with a single 4-vector output may name it otherwise.
//  - Or one combined block outputs both (an end-to-end policy, a replay of recorded inputs); then
//    the two other slots stay empty.
//  - A slot left empty becomes a diagram input port of that name (how a learning environment
//    feeds actions in).
// Each input port of a block is connected by its name to the closed-loop signal of that name:
// "desired_pose", "desired_velocity", "desired_acceleration" (3 each, from the trajectory),
// "measured_pose", "measured_velocity" (3 each, with measurement noise), "realized_sliders" (4,
// after the speed clamp), "realized_tensions" (4, after the tension limits), and, for the tension
// block, "slider_command" (4).
struct ControllerBlocks {
  std::unique_ptr<systems::System> slider;
  std::unique_ptr<systems::System> tension;
  std::unique_ptr<systems::System> combined;
};

struct ClosedLoopOptions {
  bool measurement_noise = true;
  bool log = true;  // record the LogColumnNames() signals every simulation.log_period_s
  // The log is pre-sized for episodes this long, so that recording them allocates nothing; a
  // longer one grows it (and allocates) as it goes.
  double expected_duration_s = 20.0;
};

// The closed-loop rCDPR diagram: trajectory source -> controller blocks -> slider clamp (eq. 1) and
// tension limits -> plant (eq. 2) -> measurement noise -> back to the controllers, plus a logger.
// Between the tension block and the plant sits a Saturation named "tension_limits" that clips
// every commanded tension into [robot.tension_min_n, robot.tension_max_n]: a controller never
// drives the plant outside the limits, and the log's tau1..tau4 (like "realized_tensions") are
// the clipped values. The slider commands go through the SliderClamp (speed limit and travel).
// It exports every signal above, and "pose", "velocity" (true state) and "pose_quality" (kappa,
// lambda at the true pose) as diagram outputs, so that it can be nested (e.g. in a learning
// environment). Swapping a block is one argument. Subsystem names: "trajectory", "plant",
// "slider_clamp", "tension_limits", "measurement_noise", the blocks' own names, "log_signals" and
// "log".
//
// The simulated robot may differ from the one the controllers believe (config.true_robot,
// RobotDeviations): the reference is drawn on the nominal robot (config.robot, model()), the plant
// and the clamp are the true robot's, "actuator_delay", "actuator_rate_limit" and "actuator_lag"
// stand between the limits and the plant (the applied tensions are then "realized_tensions", as a
// load cell measures them), and "pose_delay" and "velocity_delay" between the plant and the noise.
// A nominal true robot adds none of them: the diagram is the one above.
class ClosedLoop {
 public:
  ClosedLoop(const CdprConfig& config, ControllerBlocks blocks, const ClosedLoopOptions& options = {});

  const diagrams::Diagram& diagram() const { return *diagram_; }
  // Hands the diagram over (to nest it); the accessors below stay valid while it lives.
  std::unique_ptr<diagrams::Diagram> ReleaseDiagram() { return std::move(diagram_); }

  // Sets up `context` (of the closed-loop diagram; a root context should first be reset with
  // SetDefaultContext) for one episode: the random seed (which draws the trajectory and the noise),
  // the platform at rest at the trajectory's start pose, the sliders at `initial_sliders_m`.
  void PrepareEpisode(systems::Context* context, std::uint64_t seed, const Eigen::Vector4d& initial_sliders_m) const;
  double GetDuration(const systems::Context& context) const;
  // The log (needs options.log).
  const systems::VectorLog& GetLog(const systems::Context& context) const;
  // The log's rows, in order (time is the log's sample time).
  static const std::vector<std::string>& LogColumnNames();
  // The log row of a column of LogColumnNames() (e.g. "x", "tau1", "ls_cmd1", "kappa"); throws
  // std::invalid_argument for another name. Read rows through it, never by number.
  static int LogRow(const std::string& column);

  const CdprConfig& config() const { return config_; }
  // The nominal robot's model, which the controllers believe; the plant's (the true robot's, which
  // differs by config.true_robot) is plant().model().
  const CdprModel& model() const { return model_; }
  const CdprPlant& plant() const { return *plant_; }
  const BezierTrajectorySource& trajectory() const { return *trajectory_; }
  const SliderClamp& slider_clamp() const { return *clamp_; }
  const systems::System& tension_limits() const { return *tension_limits_; }
  // The blocks given (a combined block is both); null for an empty slot.
  const systems::System* slider_block() const { return slider_block_; }
  const systems::System* tension_block() const { return tension_block_; }

 private:
  const systems::Context& Find(const systems::System& subsystem, const systems::Context& context) const;

  CdprConfig config_;
  CdprModel model_;
  std::unique_ptr<diagrams::Diagram> diagram_;
  const diagrams::Diagram* diagram_view_ = nullptr;
  const CdprPlant* plant_ = nullptr;
  const BezierTrajectorySource* trajectory_ = nullptr;
  const SliderClamp* clamp_ = nullptr;
  const systems::DelayLine* pose_delay_ = nullptr;
  const systems::DelayLine* velocity_delay_ = nullptr;
  const systems::System* tension_limits_ = nullptr;
  const systems::VectorLogSink* log_ = nullptr;
  const systems::System* slider_block_ = nullptr;
  const systems::System* tension_block_ = nullptr;
};

}  // namespace rcdpr::cdpr
