#include "cdpr/controllers/lqr_tracking_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "cdpr/blocks/cdpr_plant.h"
#include "systems/analysis/linear_quadratic_regulator.h"
#include "systems/analysis/linearize.h"
#include "systems/analysis/simulator.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class LqrTracking : public ::testing::Test {
 protected:
  LqrTracking() : config_(test::DefaultConfig()), model_(config_.robot) {}

  // Q and R of the default weights by Bryson's rule, computed here from the documented scales.
  Eigen::MatrixXd BrysonQ() const {
    Eigen::Matrix<double, 6, 1> scale;
    scale << 0.01, 0.01, 0.01, 0.1, 0.1, 0.1;
    return scale.cwiseInverse().cwiseAbs2().asDiagonal();
  }
  Eigen::MatrixXd BrysonR() const {
    const double force = config_.robot.tension_max_n - config_.robot.tension_min_n;
    return Eigen::Vector3d(force, force, force * config_.robot.platform_width_m / 2)
        .cwiseInverse()
        .cwiseAbs2()
        .asDiagonal();
  }

  CdprConfig config_;
  CdprModel model_;
};

// Finite differences of the real plant: with zero tensions the pose does not enter the dynamics,
// so A is the wrench-coordinate A; and the tension input's B is the wrench B times P(x, l_s).
TEST_F(LqrTracking, PlatformWrenchDynamicsIsTheLinearisedPlant) {
  CdprPlant plant(model_);
  auto context = plant.CreateDefaultContext();
  const Eigen::Vector3d pose(0.41, 0.45, 0.1);
  const Eigen::Vector4d sliders(0.1, 0.2, 0.05, 0.3);
  plant.SetPose(context.get(), pose, Eigen::Vector3d(0.05, -0.02, 0.3));
  plant.get_input_port(0).FixValue(context.get(), Eigen::Vector4d::Zero());
  plant.get_input_port(1).FixValue(context.get(), sliders);
  systems::LinearizeOptions options;
  options.input_port = 0;
  const systems::LinearSystemMatrices plant_linear = systems::Linearize(plant, *context, options);
  const systems::LinearSystemMatrices wrench_linear = PlatformWrenchDynamics(model_);
  EXPECT_LT((plant_linear.A - wrench_linear.A).norm(), 1e-7 * wrench_linear.A.norm());
  const Eigen::MatrixXd expected_b = wrench_linear.B * model_.CalcPullingMap(pose, sliders);
  EXPECT_LT((plant_linear.B - expected_b).norm(), 1e-7 * expected_b.norm());
}

// The gain against DiscreteLqr on a hold discretisation built independently: A_d = exp(A T) and
// B_d = integral over [0, T] of exp(A s) B ds by Simpson's rule.
TEST_F(LqrTracking, GainIsTheDiscreteLqrOfThePlatformUnderAHold) {
  const double period_s = config_.simulation.control_period_s;
  const LqrTrackingController controller(model_, {}, period_s);
  const systems::LinearSystemMatrices linear = PlatformWrenchDynamics(model_);
  const Eigen::MatrixXd A_d = (linear.A * period_s).exp();
  const int intervals = 400;
  const double h = period_s / intervals;
  Eigen::MatrixXd integral = Eigen::MatrixXd::Zero(6, 6);
  for (int i = 0; i <= intervals; ++i) {
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    integral += weight * (linear.A * (i * h)).exp();
  }
  const Eigen::MatrixXd B_d = integral * (h / 3.0) * linear.B;
  const systems::LqrSolution lqr = systems::DiscreteLqr(A_d, B_d, BrysonQ(), BrysonR());
  EXPECT_LT((controller.gain() - lqr.K).norm(), 1e-8 * lqr.K.norm()) << controller.gain();
}

// As the period shrinks, the sampled design approaches ContinuousLqr's gain on the same Q, R
// (scaling Q and R together by T does not change K): an independent check of the two solvers.
TEST_F(LqrTracking, FastSamplingApproachesTheContinuousLqr) {
  const systems::LinearSystemMatrices linear = PlatformWrenchDynamics(model_);
  const systems::LqrSolution continuous = systems::ContinuousLqr(linear.A, linear.B, BrysonQ(), BrysonR());
  const LqrTrackingController controller(model_, {}, 1e-5);
  EXPECT_LT((controller.gain() - continuous.K).norm(), 1e-2 * continuous.K.norm()) << controller.gain() << "\n"
                                                                                   << continuous.K;
}

// One control step with fixed inputs: the tensions produce w = M x_d'' + D x_d' - K e.
TEST_F(LqrTracking, CommandsFeedForwardMinusGainTimesError) {
  const LqrTrackingController controller(model_, {}, config_.simulation.control_period_s);
  systems::Simulator simulator(controller);
  systems::Context& context = simulator.get_mutable_context();
  const Eigen::Vector3d desired_pose(0.43, 0.43, 0.0), pose(0.432, 0.429, 0.004);
  const Eigen::Vector3d desired_velocity(0.05, -0.03, 0.0), velocity(0.04, -0.02, 0.01);
  const Eigen::Vector3d desired_acceleration(0.2, 0.1, 0.0);
  const Eigen::Vector4d sliders = Eigen::Vector4d::Zero();
  const Eigen::Vector3d inputs[] = {desired_pose, desired_velocity, desired_acceleration, pose, velocity};
  for (int i = 0; i < 5; ++i) controller.get_input_port(i).FixValue(&context, inputs[i]);
  controller.get_input_port(5).FixValue(&context, sliders);
  simulator.AdvanceTo(0.01);  // runs the update at t = 0
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = pose - desired_pose;
  error.tail<3>() = velocity - desired_velocity;
  const Eigen::Vector3d expected = model_.mass_matrix() * desired_acceleration +
                                   model_.damping_matrix() * desired_velocity - controller.gain() * error;
  const Eigen::Vector4d tensions = controller.get_output_port(0).Eval(simulator.get_context());
  ASSERT_EQ(controller.num_infeasible_steps(simulator.get_context()), 0);
  EXPECT_LT((model_.CalcPullingMap(pose, sliders) * tensions - expected).norm(), 1e-9);
}

TEST_F(LqrTracking, RejectsNonPositiveScales) {
  LqrTrackingWeights weights;
  weights.pose_error_scale[1] = 0.0;
  EXPECT_THAT([&] { LqrTrackingController(model_, weights, 0.05); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("LqrTrackingController: the error and wrench scales")));
}

}  // namespace
}  // namespace rcdpr::cdpr
