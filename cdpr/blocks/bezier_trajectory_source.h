#pragma once

#include <cstdint>
#include <optional>

#include "cdpr/model/bezier_trajectory.h"
#include "cdpr/model/cdpr_model.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// How random reference trajectories are drawn.
struct TrajectoryConfig {
  int num_waypoints = 4;
  double spacing_min_m = 0.08;  // distance between consecutive waypoints, drawn uniformly
  double spacing_max_m = 0.15;
  double peak_speed_m_per_s = 0.1;
  double kappa_margin = 0.05;       // kappa of the fixed robot (sliders at 0, phi = 0) must exceed it
  double workspace_margin_m = 0.1;  // waypoints and path keep this far from the frame
  int max_attempts = 1000;
};

// The reference source of Section V-A: a BezierTrajectory through random waypoints, drawn anew
// from the Context's random seed. Waypoints are a random walk (uniform direction, spacing in
// [min, max]) inside the frame less a margin, and the fixed robot (sliders at 0, phi = 0) has
// kappa above the margin at every waypoint and at points every 2 mm along the path; a draw that
// violates this is rejected. The draws come from RandomGenerator(seed) in this order, so a seed
// gives the same reference everywhere: the first waypoint x, then y, each Uniform(margin,
// side - margin); each next one a heading Uniform(-pi, pi), then a distance Uniform(min, max). Ports: outputs "pose",
// "velocity", "acceleration" (3 each, phi_d = 0; depend on time and the trajectory). Parameters: abstract parameter 0,
// the trajectory (drawn when a context is created or re-seeded, so it is never empty in a context).
class BezierTrajectorySource final : public systems::LeafSystem {
 public:
  BezierTrajectorySource(const CdprModel& model, const TrajectoryConfig& config);

  // Draws the trajectory for context->get_random_seed(); throws std::runtime_error when no
  // admissible trajectory is found in config.max_attempts draws.
  void SetRandomState(systems::Context* context) const override;
  // Replaces the context's trajectory (same number of waypoints as the configuration).
  void SetTrajectory(systems::Context* context, const BezierTrajectory& trajectory) const;
  BezierTrajectory GetTrajectory(const systems::Context& context) const;
  double GetDuration(const systems::Context& context) const;

  // A trajectory as SetRandomState would draw it for `seed`.
  BezierTrajectory DrawTrajectory(std::uint64_t seed) const;
  // True when the fixed robot is admissible (kappa above the margin, inside the margin) at `point`.
  bool IsAdmissible(const Eigen::Vector2d& point) const;

 private:
  void CalcOutput(const systems::Context& context, int which, Eigen::Ref<Eigen::VectorXd> value) const;
  const BezierTrajectory& Trajectory(const systems::Context& context) const;

  CdprModel model_;
  TrajectoryConfig config_;
};

}  // namespace rcdpr::cdpr
