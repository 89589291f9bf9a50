#include "cdpr/blocks/cdpr_plant.h"

#include <gtest/gtest.h>

#include <random>

#include "cdpr/controllers/tension_distribution.h"
#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/random_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

TEST(CdprPlant, HasTheDeclaredPortsAndFeedthrough) {
  const CdprPlant plant(CdprModel(test::DefaultConfig().robot));
  EXPECT_EQ(plant.num_continuous_states(), 6);
  EXPECT_EQ(plant.GetInputPort("tensions").size(), 4);
  EXPECT_EQ(plant.GetOutputPort("pose_quality").size(), 2);
  EXPECT_FALSE(plant.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(plant.HasDirectFeedthrough(1, 2));  // pose quality depends on the sliders
  EXPECT_FALSE(plant.HasDirectFeedthrough(0, 2));
}

TEST(CdprPlant, StaysPutUnderConstantBalancedTensions) {
  const CdprModel model(test::DefaultConfig().robot);
  const Eigen::Vector3d pose(0.43, 0.45, 0.0);
  const Eigen::Vector4d sliders(0.2, 0.1, 0.15, 0.05);  // kappa 0.68 here
  const TensionSolution balance =
      TensionDistribution(model).Solve(model.CalcPullingMap(pose, sliders), Eigen::Vector3d::Zero());
  ASSERT_TRUE(balance.feasible);
  diagrams::DiagramBuilder builder;
  auto* tensions =
      builder.AddNamedSystem("tensions", std::make_unique<systems::ConstantVectorSource>(balance.tensions_n));
  auto* positions = builder.AddNamedSystem("sliders", std::make_unique<systems::ConstantVectorSource>(sliders));
  auto* plant = builder.AddSystem<CdprPlant>(model);
  builder.Connect(tensions->get_output_port(0), plant->GetInputPort("tensions"));
  builder.Connect(positions->get_output_port(0), plant->GetInputPort("sliders"));
  auto diagram = builder.Build("equilibrium");
  systems::IntegratorConfig config;
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  systems::Simulator simulator(*diagram, nullptr, config);
  plant->SetPose(&diagram->GetMutableSubsystemContext(*plant, &simulator.get_mutable_context()), pose,
                 Eigen::Vector3d::Zero());
  simulator.AdvanceTo(5.0);
  const auto state = diagram->GetSubsystemContext(*plant, simulator.get_context()).get_continuous_state();
  EXPECT_LT((state.head<3>() - pose).norm(), 1e-10);
  EXPECT_LT(state.tail<3>().norm(), 1e-10);
}

// Integrates the power of the cable forces, v . P tau, and of the damping, v . D v.
class PowerMeter final : public systems::LeafSystem {
 public:
  explicit PowerMeter(const CdprModel& model) : systems::LeafSystem("power"), model_(model) {
    DeclareVectorInputPort("pose", 3);
    DeclareVectorInputPort("velocity", 3);
    DeclareVectorInputPort("tensions", 4);
    DeclareVectorInputPort("sliders", 4);
    DeclareContinuousState(2);
  }
  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    const Eigen::Vector3d v = get_input_port(1).Eval(context);
    const Eigen::Vector3d wrench =
        model_.CalcPullingMap(get_input_port(0).Eval(context), get_input_port(3).Eval(context)) *
        Eigen::Vector4d(get_input_port(2).Eval(context));
    derivatives[0] = v.dot(wrench);
    derivatives[1] = v.dot(model_.damping_matrix() * v);
  }

 private:
  CdprModel model_;
};

TEST(CdprPlant, KineticEnergyChangeEqualsCableWorkMinusDampingLosses) {
  const CdprModel model(test::DefaultConfig().robot);
  diagrams::DiagramBuilder builder;
  // Random tensions around a balanced set, redrawn every 50 ms; sliders fixed.
  auto* noise = builder.AddSystem<systems::RandomSource>(systems::RandomSource::Distribution::kUniform, 4, 0.05);
  auto* scale = builder.AddSystem<systems::Gain>(0.3, 4);
  auto* base =
      builder.AddNamedSystem("base", std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Constant(0.6)));
  auto* sum = builder.AddSystem<systems::Adder>(2, 4);
  auto* sliders = builder.AddNamedSystem(
      "sliders", std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d(0.1, 0.3, 0.2, 0.0)));
  auto* plant = builder.AddSystem<CdprPlant>(model);
  auto* meter = builder.AddSystem<PowerMeter>(model);
  builder.Connect(*noise, *scale);
  builder.Connect(scale->get_output_port(0), sum->get_input_port(0));
  builder.Connect(base->get_output_port(0), sum->get_input_port(1));
  builder.Connect(sum->get_output_port(0), plant->GetInputPort("tensions"));
  builder.Connect(sliders->get_output_port(0), plant->GetInputPort("sliders"));
  builder.Connect(plant->GetOutputPort("pose"), meter->GetInputPort("pose"));
  builder.Connect(plant->GetOutputPort("velocity"), meter->GetInputPort("velocity"));
  builder.Connect(sum->get_output_port(0), meter->GetInputPort("tensions"));
  builder.Connect(sliders->get_output_port(0), meter->GetInputPort("sliders"));
  auto diagram = builder.Build("energy");
  systems::IntegratorConfig config;
  config.relative_tolerance = 1e-11;
  config.absolute_tolerance = 1e-13;
  systems::Simulator simulator(*diagram, nullptr, config);
  simulator.get_mutable_context().SetRandomSeed(3);
  plant->SetPose(&diagram->GetMutableSubsystemContext(*plant, &simulator.get_mutable_context()),
                 Eigen::Vector3d(0.43, 0.43, 0.0), Eigen::Vector3d(0.05, -0.02, 0.1));
  const Eigen::Matrix3d mass = model.mass_matrix();
  auto kinetic = [&](const systems::Context& root) {
    const Eigen::Vector3d v = diagram->GetSubsystemContext(*plant, root).get_continuous_state().tail<3>();
    return 0.5 * v.dot(mass * v);
  };
  const double initial = kinetic(simulator.get_context());
  simulator.AdvanceTo(2.0);
  const double final_energy = kinetic(simulator.get_context());
  const auto work = diagram->GetSubsystemContext(*meter, simulator.get_context()).get_continuous_state();
  ASSERT_GT(std::abs(work[0]), 1e-4);  // the cables did real work
  EXPECT_NEAR(final_energy - initial, work[0] - work[1], 1e-9 * std::max(1.0, std::abs(work[0])));
}

}  // namespace
}  // namespace rcdpr::cdpr
