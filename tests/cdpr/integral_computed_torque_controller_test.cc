#include "cdpr/controllers/integral_computed_torque_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "cdpr/controllers/tension_distribution.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class IntegralComputedTorque : public ::testing::Test {
 protected:
  IntegralComputedTorque() : config_(test::DefaultConfig()), model_(config_.robot) {}

  // The controller alone, its inputs fixed: the platform at `pose` at rest, the reference at
  // `desired` at rest, the sliders at `sliders`; advanced through `steps` control updates.
  Eigen::Vector4d TensionsAfter(const IntegralComputedTorqueController& controller, const Eigen::Vector3d& pose,
                                const Eigen::Vector3d& desired, int steps) const {
    systems::Simulator simulator(controller);
    systems::Context& context = simulator.get_mutable_context();
    controller.GetInputPort("desired_pose").FixValue(&context, desired);
    for (const char* zero : {"desired_velocity", "desired_acceleration", "measured_velocity"}) {
      controller.GetInputPort(zero).FixValue(&context, Eigen::Vector3d::Zero());
    }
    controller.GetInputPort("measured_pose").FixValue(&context, pose);
    controller.GetInputPort("realized_sliders").FixValue(&context, sliders_);
    simulator.AdvanceTo((steps - 0.5) * period_);
    return controller.GetOutputPort("tension_command").Eval(simulator.get_context());
  }

  CdprConfig config_;
  CdprModel model_;
  const double period_ = 0.05;
  const Eigen::Vector4d sliders_ = Eigen::Vector4d(0.2, 0.25, 0.3, 0.15);
};

// By hand: at rest, the k-th update (k = 0, 1, ...) commands w = M (Kp e + Ki z_k) with
// z_k = k T e, and its tensions are the distribution's for that wrench.
TEST_F(IntegralComputedTorque, IntegratesThePoseErrorEveryControlPeriod) {
  const Eigen::Vector3d ki(100.0, 150.0, 50.0);
  const IntegralComputedTorqueController controller(model_, config_.controller, period_, ki);
  const Eigen::Vector3d pose(0.43, 0.43, 0.0), desired(0.431, 0.4285, 0.002);
  const Eigen::Vector3d error = desired - pose;
  const TensionDistribution distribution(model_);
  const auto& gains = config_.controller;
  for (const int steps : {1, 2, 5}) {
    const Eigen::Vector3d integral = (steps - 1) * period_ * error;
    const Eigen::Vector3d wrench =
        model_.mass_matrix() * (gains.position_gain_per_s2.cwiseProduct(error) + ki.cwiseProduct(integral));
    const TensionSolution expected = distribution.Solve(model_.CalcPullingMap(pose, sliders_), wrench);
    ASSERT_TRUE(expected.feasible);
    EXPECT_LT((TensionsAfter(controller, pose, desired, steps) - expected.tensions_n).norm(), 1e-12) << steps;
  }
}

// While the wrench cannot be met within the tension limits, the integral stands still: the
// command stays the first step's.
TEST_F(IntegralComputedTorque, DoesNotWindUpWhileTheTensionsSaturate) {
  const IntegralComputedTorqueController controller(model_, config_.controller, period_);
  const Eigen::Vector3d pose(0.43, 0.43, 0.0), desired(0.53, 0.43, 0.0);  // 100 mm away: 10 N wanted
  const TensionDistribution distribution(model_);
  const Eigen::Vector3d wrench =
      model_.mass_matrix() * config_.controller.position_gain_per_s2.cwiseProduct(desired - pose);
  ASSERT_FALSE(distribution.Solve(model_.CalcPullingMap(pose, sliders_), wrench).feasible);
  const Eigen::Vector4d first = TensionsAfter(controller, pose, desired, 1);
  EXPECT_EQ(TensionsAfter(controller, pose, desired, 20), first);
}

TEST_F(IntegralComputedTorque, WithoutIntegralGainItIsComputedTorque) {
  ClosedLoopOptions options;
  options.measurement_noise = false;
  const auto run = [&](std::unique_ptr<systems::System> tension) {
    ControllerBlocks blocks;
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.tension = std::move(tension);
    ClosedLoop loop(config_, std::move(blocks), options);
    systems::Simulator simulator(loop.diagram(), nullptr, config_.simulation.integrator);
    loop.PrepareEpisode(&simulator.get_mutable_context(), 4, Eigen::Vector4d::Zero());
    simulator.AdvanceTo(2.0);
    return Eigen::MatrixXd(loop.GetLog(simulator.get_context()).data());
  };
  const double period = config_.simulation.control_period_s;
  EXPECT_EQ(run(std::make_unique<IntegralComputedTorqueController>(model_, config_.controller, period,
                                                                   Eigen::Vector3d::Zero())),
            run(std::make_unique<ComputedTorqueController>(model_, config_.controller, period)));
}

// A robot whose rails sit 5 mm further along x than its model says: the tensions the model
// distributes produce a wrench off by a slowly varying bias, which computed torque's PD law holds
// against with a standing error; the integral takes most of it out, in position and orientation.
// (Against a velocity-proportional error, an unmodelled damping, it does little: 3.35 -> 3.20 mm
// when this test was written; integral action answers biases, not the model's dynamics.)
TEST_F(IntegralComputedTorque, RemovesTheBiasOfAGeometricMismatch) {
  CdprConfig true_robot = config_;
  for (CableMount& cable : true_robot.robot.cables) cable.rail_origin_m += Eigen::Vector2d(0.005, 0.0);
  ClosedLoopOptions options;
  options.measurement_noise = false;
  const double period = config_.simulation.control_period_s;
  const auto run = [&](std::unique_ptr<systems::System> tension) {
    ControllerBlocks blocks;
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.tension = std::move(tension);
    ClosedLoop loop(true_robot, std::move(blocks), options);
    systems::Simulator simulator(loop.diagram(), nullptr, config_.simulation.integrator);
    loop.PrepareEpisode(&simulator.get_mutable_context(), 4, Eigen::Vector4d::Zero());
    simulator.AdvanceTo(loop.GetDuration(simulator.get_context()));
    return CalcEpisodeMetrics(loop.GetLog(simulator.get_context()));
  };
  const EpisodeMetrics pd = run(std::make_unique<ComputedTorqueController>(model_, config_.controller, period));
  const EpisodeMetrics pid =
      run(std::make_unique<IntegralComputedTorqueController>(model_, config_.controller, period));
  EXPECT_GT(pd.position_rmse_mm, 0.5);
  EXPECT_LT(pid.position_rmse_mm, 0.7 * pd.position_rmse_mm);
  EXPECT_LT(pid.orientation_rms_deg, 0.7 * pd.orientation_rms_deg);
}

TEST_F(IntegralComputedTorque, RejectsNegativeGains) {
  EXPECT_THAT([&] { IntegralComputedTorqueController(model_, config_.controller, period_, Eigen::Vector3d(1, -1, 1)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("integral gains must be finite and >= 0")));
}

}  // namespace
}  // namespace rcdpr::cdpr
