#include "cdpr/blocks/bezier_trajectory_source.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "systems/framework/random_generator.h"
#include "systems/math/constants.h"

namespace rcdpr::cdpr {
namespace {

constexpr double kPathCheckSpacingM = 0.002;
constexpr int kTriesPerWaypoint = 100;

}  // namespace

BezierTrajectorySource::BezierTrajectorySource(const CdprModel& model, const TrajectoryConfig& config)
    : systems::LeafSystem("trajectory"), model_(model), config_(config) {
  const double side_m = model.parameters().frame_side_m;
  const bool valid = config.num_waypoints >= 2 && config.spacing_min_m > 0.0 &&
                     config.spacing_min_m <= config.spacing_max_m && config.peak_speed_m_per_s > 0.0 &&
                     config.workspace_margin_m >= 0.0 && 2.0 * config.workspace_margin_m < side_m &&
                     config.max_attempts >= 1 && config.kappa_margin < 1.0;
  if (!valid) {
    throw std::invalid_argument(
        "BezierTrajectorySource: needs >= 2 waypoints, 0 < spacing_min <= spacing_max, peak speed > 0, "
        "0 <= workspace margin < half the frame, kappa margin < 1 and max_attempts >= 1");
  }
  DeclareAbstractParameter(std::optional<BezierTrajectory>());
  const char* names[3] = {"pose", "velocity", "acceleration"};
  for (int which = 0; which < 3; ++which) {
    DeclareVectorOutputPort(
        names[which], 3,
        [this, which](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> value) {
          CalcOutput(context, which, value);
        },
        systems::Prerequisites::Time() | systems::Prerequisites::Parameters());
  }
}

bool BezierTrajectorySource::IsAdmissible(const Eigen::Vector2d& point) const {
  const double low = config_.workspace_margin_m;
  const double high = model_.parameters().frame_side_m - config_.workspace_margin_m;
  if ((point.array() < low).any() || (point.array() > high).any()) return false;
  const PoseQuality quality =
      model_.CalcPoseQuality(Eigen::Vector3d(point.x(), point.y(), 0.0), Eigen::Vector4d::Zero());
  return quality.kappa > config_.kappa_margin;
}

BezierTrajectory BezierTrajectorySource::DrawTrajectory(std::uint64_t seed) const {
  systems::RandomGenerator generator(seed);
  const double side_m = model_.parameters().frame_side_m;
  const double low_m = config_.workspace_margin_m, high_m = side_m - config_.workspace_margin_m;
  for (int attempt = 0; attempt < config_.max_attempts; ++attempt) {
    std::vector<Eigen::Vector2d> waypoints;
    for (int tries = 0; tries < kTriesPerWaypoint && waypoints.empty(); ++tries) {
      // x before y, in separate statements: the order in which a constructor's arguments are
      // evaluated differs between compilers.
      const double x = generator.Uniform(low_m, high_m);
      const double y = generator.Uniform(low_m, high_m);
      const Eigen::Vector2d candidate(x, y);
      if (IsAdmissible(candidate)) waypoints.push_back(candidate);
    }
    while (!waypoints.empty() && static_cast<int>(waypoints.size()) < config_.num_waypoints) {
      bool placed = false;
      for (int tries = 0; tries < kTriesPerWaypoint && !placed; ++tries) {
        const double angle = generator.Uniform(-systems::kPi, systems::kPi);
        const double distance = generator.Uniform(config_.spacing_min_m, config_.spacing_max_m);
        const Eigen::Vector2d candidate =
            waypoints.back() + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        if (IsAdmissible(candidate)) {
          waypoints.push_back(candidate);
          placed = true;
        }
      }
      if (!placed) waypoints.clear();
    }
    if (waypoints.empty()) continue;
    BezierTrajectory trajectory = BezierTrajectory::ThroughWaypoints(waypoints, config_.peak_speed_m_per_s);
    const double step_s = kPathCheckSpacingM / config_.peak_speed_m_per_s;
    bool admissible = true;
    for (double t = 0.0; t <= trajectory.duration_s() + step_s && admissible; t += step_s) {
      admissible = IsAdmissible(trajectory.Evaluate(t).pose.head<2>());
    }
    if (admissible) return trajectory;
  }
  throw std::runtime_error("BezierTrajectorySource: no trajectory with kappa > " +
                           std::to_string(config_.kappa_margin) + " along its path found in " +
                           std::to_string(config_.max_attempts) + " draws for its random seed " + std::to_string(seed) +
                           "; lower trajectory.kappa_margin, the waypoint spacing or the workspace margin");
}

void BezierTrajectorySource::SetRandomState(systems::Context* context) const {
  SetTrajectory(context, DrawTrajectory(context->get_random_seed()));
}

void BezierTrajectorySource::SetTrajectory(systems::Context* context, const BezierTrajectory& trajectory) const {
  ValidateContext(*context, "BezierTrajectorySource::SetTrajectory");
  if (trajectory.num_waypoints() != config_.num_waypoints) {
    throw std::invalid_argument("BezierTrajectorySource::SetTrajectory: the source is configured for " +
                                std::to_string(config_.num_waypoints) + " waypoints, got a trajectory with " +
                                std::to_string(trajectory.num_waypoints()));
  }
  context->get_mutable_abstract_parameter<std::optional<BezierTrajectory>>(0) = trajectory;
}

BezierTrajectory BezierTrajectorySource::GetTrajectory(const systems::Context& context) const {
  ValidateContext(context, "BezierTrajectorySource::GetTrajectory");
  return Trajectory(context);
}

double BezierTrajectorySource::GetDuration(const systems::Context& context) const {
  ValidateContext(context, "BezierTrajectorySource::GetDuration");
  return Trajectory(context).duration_s();
}

const BezierTrajectory& BezierTrajectorySource::Trajectory(const systems::Context& context) const {
  const auto& trajectory = context.get_abstract_parameter<std::optional<BezierTrajectory>>(0);
  if (!trajectory.has_value()) {
    throw std::logic_error("BezierTrajectorySource: " + context.DescribeSystem() + " has no trajectory");
  }
  return *trajectory;
}

void BezierTrajectorySource::CalcOutput(const systems::Context& context, int which,
                                        Eigen::Ref<Eigen::VectorXd> value) const {
  const TrajectorySample sample = Trajectory(context).Evaluate(context.get_time());
  value = which == 0 ? sample.pose : which == 1 ? sample.velocity : sample.acceleration;
}

}  // namespace rcdpr::cdpr
