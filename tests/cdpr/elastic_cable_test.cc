// Elastic cables and their winches (cdpr/model/elastic_cable.h) against closed forms, and the
// plant with elastic cables against the rigid plant they tend to.
#include "cdpr/model/elastic_cable.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "cdpr/blocks/cdpr_plant.h"
#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A mass m on one cable anchored at x = 0 (its length is x), its rest length L0 held (the winch
// locked), pulled away by a constant force F: m x'' = F - T(x, x'). State [x, x'].
class MassOnACable final : public systems::LeafSystem {
 public:
  MassOnACable(const ElasticCables& cables, double mass_kg, double rest_length_m, double force_n)
      : LeafSystem("mass_on_a_cable"),
        cables_(cables),
        mass_kg_(mass_kg),
        rest_length_m_(rest_length_m),
        force_n_(force_n) {
    DeclareContinuousState(2);
  }

 private:
  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    const auto x = context.get_continuous_state();
    const double tension = ElasticCableTension(cables_, x[0], rest_length_m_, x[1], 0.0);
    derivatives << x[1], (force_n_ - tension) / mass_kg_;
  }

  ElasticCables cables_;
  double mass_kg_, rest_length_m_, force_n_;
};

// Undamped, the mass oscillates about the static stretch F L0 / EA at omega = sqrt(EA / (L0 m)):
// x(t) = L0 (1 + F / EA) + A cos(omega t) from rest at amplitude A.
TEST(ElasticCable, AMassOnACableRingsAtItsNaturalFrequencyAboutTheStaticStretch) {
  ElasticCables cables;
  cables.axial_stiffness_n = 2000.0;
  const double mass = 0.1, rest = 0.4, force = 1.5, amplitude = 1e-4;
  const double stretch = force * rest / cables.axial_stiffness_n;            // 0.3 mm
  const double omega = std::sqrt(cables.axial_stiffness_n / (rest * mass));  // 223.6 rad/s
  MassOnACable system(cables, mass, rest, force);
  systems::IntegratorConfig integrator;
  integrator.relative_tolerance = 1e-10;
  integrator.absolute_tolerance = 1e-12;
  systems::Simulator simulator(system, nullptr, integrator);
  simulator.get_mutable_context().SetContinuousState(Eigen::Vector2d(rest + stretch + amplitude, 0.0));
  for (const double t : {0.003, 0.01, 0.0281, 0.1}) {
    simulator.AdvanceTo(t);
    EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], rest + stretch + amplitude * std::cos(omega * t),
                1e-8)
        << "t = " << t;
  }
}

// With damping the ring dies out and the cable settles at the static stretch, pulling F.
TEST(ElasticCable, ADampedCableSettlesAtTheStaticStretch) {
  ElasticCables cables;
  cables.axial_stiffness_n = 2000.0;
  cables.damping_n_s_per_m = 20.0;
  MassOnACable system(cables, 0.1, 0.4, 1.5);
  systems::Simulator simulator(system);
  simulator.get_mutable_context().SetContinuousState(Eigen::Vector2d(0.4, 0.0));
  simulator.AdvanceTo(1.0);
  const auto x = simulator.get_context().get_continuous_state();
  EXPECT_NEAR(x[0] - 0.4, 1.5 * 0.4 / 2000.0, 1e-9);
  EXPECT_NEAR(ElasticCableTension(cables, x[0], 0.4, x[1], 0.0), 1.5, 1e-6);
}

// A winch reeling a cable whose far end is fixed (length L): m_w L0'' = T - tau_c - b_w L0' with
// T = (EA / L0)(L - L0). Undamped about the command it rings at sqrt(k / m_w) (k = EA / L0 at the
// equilibrium); damped it settles where the cable pulls the command: the tension a still robot
// gets is the commanded one.
class WinchOnAFixedCable final : public systems::LeafSystem {
 public:
  WinchOnAFixedCable(const ElasticCables& cables, double length_m, double commanded_n)
      : LeafSystem("winch"), cables_(cables), length_m_(length_m), commanded_n_(commanded_n) {
    DeclareContinuousState(2);
  }

 private:
  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    const auto s = context.get_continuous_state();
    const double tension = ElasticCableTension(cables_, length_m_, s[0], 0.0, s[1]);
    derivatives << s[1], WinchAcceleration(cables_, tension, commanded_n_, s[1]);
  }

  ElasticCables cables_;
  double length_m_, commanded_n_;
};

TEST(ElasticCable, AWinchOnAStillCableSettlesAtTheCommandedTension) {
  ElasticCables cables;
  cables.axial_stiffness_n = 1000.0;
  cables.winch_mass_kg = 0.01;
  cables.winch_damping_n_s_per_m = 2.0;
  WinchOnAFixedCable winch(cables, 0.4, 1.2);
  systems::Simulator simulator(winch);
  simulator.get_mutable_context().SetContinuousState(Eigen::Vector2d(RestLengthFor(cables, 0.4, 0.5), 0.0));
  simulator.AdvanceTo(2.0);
  const auto s = simulator.get_context().get_continuous_state();
  EXPECT_NEAR(ElasticCableTension(cables, 0.4, s[0], 0.0, s[1]), 1.2, 1e-7);
  EXPECT_NEAR(s[0], RestLengthFor(cables, 0.4, 1.2), 1e-10);
  EXPECT_NEAR(RestLengthFor(cables, 0.4, 1.2), 1000.0 * 0.4 / 1001.2, 1e-15);
}

TEST(ElasticCable, ASlackCablePullsNothing) {
  ElasticCables cables;
  cables.axial_stiffness_n = 1000.0;
  cables.damping_n_s_per_m = 5.0;
  EXPECT_EQ(ElasticCableTension(cables, 0.39, 0.4, 0.0, 0.0), 0.0);
  EXPECT_EQ(ElasticCableTension(cables, 0.4, 0.4, -0.1, 0.0), 0.0);
  EXPECT_NEAR(ElasticCableTension(cables, 0.402, 0.4, 0.01, 0.002), 1000.0 / 0.4 * 0.002 + 5.0 * 0.008, 1e-12);
}

// The closed loop of computed torque (sliders at 0, no noise) on elastic cables: as the cables
// stiffen and the winches lighten, the run tends to the rigid plant's, and the stiffest here is
// within 1 um of it over the reference (all with CVODE's BDF: the cables are stiff).
TEST(ElasticCable, StiffCablesOnLightWinchesTendToTheRigidPlant) {
  CdprConfig rigid = test::DefaultConfig();
  rigid.simulation.integrator.type = systems::IntegratorType::kCvodeBdf;
  const auto run = [&](const CdprConfig& config) {
    ControllerBlocks blocks;
    blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.tension = std::make_unique<ComputedTorqueController>(CdprModel(config.robot), config.controller,
                                                                config.simulation.control_period_s);
    ClosedLoopOptions options;
    options.measurement_noise = false;
    const ClosedLoop loop(config, std::move(blocks), options);
    systems::Simulator simulator(loop.diagram(), nullptr, config.simulation.integrator);
    loop.PrepareEpisode(&simulator.get_mutable_context(), 3, Eigen::Vector4d::Zero());
    simulator.AdvanceTo(1.5);
    const auto data = loop.GetLog(simulator.get_context()).data();
    return Eigen::MatrixXd(data.middleRows(ClosedLoop::LogRow("x"), 3));
  };
  const Eigen::MatrixXd reference = run(rigid);
  double previous = 1.0;
  for (const double stiffness : {2e3, 2e4, 2e5}) {
    CdprConfig elastic = rigid;
    elastic.true_robot.cables.axial_stiffness_n = stiffness;
    elastic.true_robot.cables.damping_n_s_per_m = 2.0;
    elastic.true_robot.cables.winch_mass_kg = 1e-3 * 2e3 / stiffness;
    elastic.true_robot.cables.winch_damping_n_s_per_m = 0.0;
    ASSERT_EQ(FindIntegratorProblem(elastic), "");
    const double difference = (run(elastic) - reference).topRows(2).cwiseAbs().maxCoeff();
    std::printf("EA %.0f N: largest position difference from the rigid plant %.3g m\n", stiffness, difference);
    EXPECT_LT(difference, previous) << stiffness;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-6);
}

// RK4's stability interval ends at 2.78 on the imaginary axis: the fastest cable mode must stay
// below it (with a margin, 2.5 / h) or the configuration is refused, naming the way out.
TEST(ElasticCable, RungeKuttaIsRefusedForCablesAboveItsStabilityLimit) {
  CdprConfig config = test::DefaultConfig();
  ASSERT_EQ(config.simulation.integrator.type, systems::IntegratorType::kRungeKutta4);
  config.true_robot.cables.axial_stiffness_n = 400.0;
  config.true_robot.cables.winch_mass_kg = 0.001;
  const double omega = FastestCableFrequency(config.true_robot.cables, config.robot.mass_kg, 0.086);
  ASSERT_LT(omega * 0.001, 2.5);  // 2157 rad/s at 1 ms
  EXPECT_EQ(FindIntegratorProblem(config), "");
  config.true_robot.cables.axial_stiffness_n = 600.0;  // 2641 rad/s
  EXPECT_THAT(FindIntegratorProblem(config),
              HasSubstr("need simulation.integrator cvode-bdf (rk4 at 0.001 s is stable below 2780 rad/s)"));
  ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.7));
  blocks.tension->set_name("held");
  EXPECT_THAT([&] { ClosedLoop(config, std::move(blocks)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ClosedLoop: elastic cables whose fastest mode")));
  config.simulation.integrator.type = systems::IntegratorType::kCvodeBdf;
  EXPECT_EQ(FindIntegratorProblem(config), "");
}

TEST(ElasticCable, ThePlantRejectsCablesWithoutStiffnessOrWinch) {
  const CdprModel model(test::DefaultConfig().robot);
  ElasticCables cables;
  cables.axial_stiffness_n = 1000.0;
  EXPECT_THAT([&] { CdprPlant(model, cables); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("a winch mass > 0 kg")));
  const CdprPlant rigid(model);
  auto context = rigid.CreateDefaultContext();
  EXPECT_THAT([&] { rigid.SetCablesAtRest(context.get(), Eigen::Vector4d::Zero(), 0.5); },
              ThrowsMessage<std::logic_error>(HasSubstr("the cables of system 'plant' are rigid")));
}

}  // namespace
}  // namespace rcdpr::cdpr
