#include "systems/analysis/linearize.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "diagrams/diagram_builder.h"
#include "systems/framework/leaf_system.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/constant_vector_source.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A damped pendulum driven by a torque: theta' = omega, omega' = -(g/l) sin(theta) - b omega / (m
// l^2) + u / (m l^2). Output "tip_and_power" = [l sin(theta), -l cos(theta), omega u] (the last
// entry feeds u through), so every one of A, B, C and D has a nonlinear, known Jacobian.
class TorquedPendulum final : public LeafSystem {
 public:
  static constexpr double kMassKg = 0.7, kLengthM = 0.4, kDampingNmsPerRad = 0.05, kGravity = 9.81;

  TorquedPendulum() : LeafSystem("pendulum") {
    DeclareVectorInputPort("torque", 1);
    DeclareContinuousState(2);
    DeclareVectorOutputPort("tip_and_power", 3, [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
      const auto x = context.get_continuous_state();
      y << kLengthM * std::sin(x[0]), -kLengthM * std::cos(x[0]), x[1] * get_input_port(0).Eval(context)[0];
    });
  }
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> d) const override {
    const auto x = context.get_continuous_state();
    const double inertia = kMassKg * kLengthM * kLengthM;
    d << x[1], -kGravity / kLengthM * std::sin(x[0]) +
                   (get_input_port(0).Eval(context)[0] - kDampingNmsPerRad * x[1]) / inertia;
  }
};

LinearizeOptions Ports(int input_port, int output_port) {
  LinearizeOptions options;
  options.input_port = input_port;
  options.output_port = output_port;
  return options;
}

TEST(Linearize, MassSpringDamperMatchesItsClosedForm) {
  const double m = 2.0, k = 30.0, c = 1.5;
  MassSpringDamper plant(m, k, c);
  auto context = plant.CreateDefaultContext();
  context->SetContinuousState(Eigen::Vector2d(0.3, -1.2));
  plant.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 4.0));
  const LinearSystemMatrices linear = Linearize(plant, *context, Ports(0, 0));
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -k / m, -c / m;
  EXPECT_TRUE(linear.A.isApprox(A, 1e-7)) << linear.A;
  EXPECT_TRUE(linear.B.isApprox(Eigen::Vector2d(0.0, 1.0 / m), 1e-7)) << linear.B;
  EXPECT_TRUE(linear.C.isApprox(Eigen::Matrix2d::Identity(), 1e-7)) << linear.C;
  EXPECT_LT(linear.D.norm(), 1e-7);
  EXPECT_EQ(context->get_continuous_state(), Eigen::Vector2d(0.3, -1.2)) << "the operating point is left unchanged";
}

TEST(Linearize, PendulumMatchesItsAnalyticJacobian) {
  TorquedPendulum pendulum;
  auto context = pendulum.CreateDefaultContext();
  const double theta = 0.8, omega = -0.5, u = 0.3;
  context->SetContinuousState(Eigen::Vector2d(theta, omega));
  pendulum.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, u));
  const LinearSystemMatrices linear = Linearize(pendulum, *context, Ports(0, 0));
  const double l = TorquedPendulum::kLengthM;
  const double inertia = TorquedPendulum::kMassKg * l * l;
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -TorquedPendulum::kGravity / l * std::cos(theta), -TorquedPendulum::kDampingNmsPerRad / inertia;
  Eigen::Matrix<double, 3, 2> C;
  C << l * std::cos(theta), 0.0, l * std::sin(theta), 0.0, 0.0, u;
  EXPECT_LT((linear.A - A).norm(), 1e-7 * A.norm()) << linear.A;
  EXPECT_LT((linear.B - Eigen::Vector2d(0.0, 1.0 / inertia)).norm(), 1e-7 / inertia) << linear.B;
  EXPECT_LT((linear.C - C).norm(), 1e-7) << linear.C;
  EXPECT_LT((linear.D - Eigen::Vector3d(0.0, 0.0, omega)).norm(), 1e-7) << linear.D;
}

TEST(Linearize, WithoutPortsGivesOnlyA) {
  MassSpringDamper plant(1.0, 4.0, 0.0);
  auto context = plant.CreateDefaultContext();
  plant.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Zero(1));
  const LinearSystemMatrices linear = Linearize(plant, *context);
  EXPECT_EQ(linear.A.rows(), 2);
  EXPECT_EQ(linear.B.cols(), 0);
  EXPECT_EQ(linear.C.rows(), 0);
  EXPECT_EQ(linear.D.size(), 0);
}

TEST(Linearize, NamesWhatIsWrong) {
  MassSpringDamper plant(1.0, 4.0, 0.0);
  auto unfixed = plant.CreateDefaultContext();
  EXPECT_THAT([&] { Linearize(plant, *unfixed, Ports(0, -1)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("input port 'force' of system 'mass_spring_damper' has no value in the operating point")));
  plant.get_input_port(0).FixValue(unfixed.get(), Eigen::VectorXd::Zero(1));
  EXPECT_THAT([&] { Linearize(plant, *unfixed, Ports(1, -1)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("input port index 1 out of range")));
  EXPECT_THAT([&] { Linearize(plant, *unfixed, Ports(-1, 2)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("output port index 2 out of range")));
  ConstantVectorSource source(Eigen::Vector2d(1.0, 2.0));
  EXPECT_THAT([&] { Linearize(source, *source.CreateDefaultContext()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("has no continuous state")));
  EXPECT_THAT([&] { Linearize(source, *unfixed); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("must be a root context of system")));
}

}  // namespace
}  // namespace rcdpr::systems
