#include "systems/analysis/simulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "diagrams/diagram_builder.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/random_source.h"
#include "systems/primitives/vector_log_sink.h"
#include "systems/primitives/zero_order_hold.h"
#include "tests/test_utilities/counting_system.h"
#include "tests/test_utilities/mass_spring_damper_solution.h"

namespace rcdpr::systems {
namespace {

using diagrams::Diagram;
using diagrams::DiagramBuilder;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kMass = 1.0, kStiffness = 4.0, kDamping = 0.4, kForce = 0.5;

// Counts its own updates: discrete state n, n <- n + 1 every period; output "n".
class Counter final : public LeafSystem {
 public:
  explicit Counter(double period_s, double offset_s = 0.0) : LeafSystem("counter") {
    const int group = DeclareDiscreteState(1);
    DeclareVectorOutputPort(
        "n", 1, [](const Context& c, Eigen::Ref<Eigen::VectorXd> y) { y = c.get_discrete_state(0); },
        Prerequisites::DiscreteState());
    DeclarePeriodicDiscreteUpdate(period_s, offset_s, group,
                                  [](const Context&, Eigen::Ref<Eigen::VectorXd> next) { next[0] += 1.0; });
  }
};

// A mass-spring-damper pushed by a constant force, starting at x = 1.
struct ForcedPlant {
  std::unique_ptr<Diagram> diagram;
  const MassSpringDamper* plant;
};

ForcedPlant MakeForcedPlant() {
  DiagramBuilder builder;
  auto* force = builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Constant(1, kForce));
  auto* plant = builder.AddSystem<MassSpringDamper>(kMass, kStiffness, kDamping);
  builder.Connect(*force, *plant);
  builder.ExportOutput(plant->get_output_port(0), "state");
  return {builder.Build("forced"), plant};
}

// Largest error against the closed form over 20 checkpoints in [0, 5] s.
double MaxErrorAgainstClosedForm(const IntegratorConfig& config) {
  ForcedPlant forced = MakeForcedPlant();
  auto context = forced.diagram->CreateDefaultContext();
  context->SetContinuousState(Eigen::Vector2d(1.0, 0.0));
  Simulator simulator(*forced.diagram, std::move(context), config);
  double max_error = 0.0;
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.25 * i;
    simulator.AdvanceTo(t);
    const Eigen::Vector2d exact = test::MassSpringDamperSolution(kMass, kDamping, kStiffness, kForce, 1.0, 0.0, t);
    max_error = std::max(max_error, (simulator.get_context().get_continuous_state() - exact).cwiseAbs().maxCoeff());
  }
  return max_error;
}

struct CvodeCase {
  IntegratorType type;
  // CVODE controls the local error per step; the global error over 5 s of a lightly damped
  // oscillator accumulates to this multiple of the tolerance (measured: BDF up to ~180x, Adams
  // up to ~10x).
  double global_error_factor;
};

class CvodeAccuracy : public ::testing::TestWithParam<CvodeCase> {};

TEST_P(CvodeAccuracy, MassSpringDamperErrorFollowsTheTolerance) {
  std::vector<double> errors;
  for (double tolerance : {1e-4, 1e-6, 1e-8, 1e-10}) {
    IntegratorConfig config;
    config.type = GetParam().type;
    config.relative_tolerance = tolerance;
    config.absolute_tolerance = tolerance;
    errors.push_back(MaxErrorAgainstClosedForm(config));
    EXPECT_LT(errors.back(), GetParam().global_error_factor * tolerance) << "tolerance " << tolerance;
  }
  // Six decades of tolerance buy at least three decades of accuracy (not always monotonically).
  EXPECT_LT(errors.back(), 1e-3 * errors.front());
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, CvodeAccuracy,
                         ::testing::Values(CvodeCase{IntegratorType::kCvodeBdf, 300.0},
                                           CvodeCase{IntegratorType::kCvodeAdams, 30.0}),
                         [](const auto& info) {
                           return info.param.type == IntegratorType::kCvodeBdf ? "Bdf" : "Adams";
                         });

TEST(Simulator, RungeKutta4ErrorIsFourthOrderInTheStep) {
  IntegratorConfig config;
  config.type = IntegratorType::kRungeKutta4;
  config.fixed_step_s = 0.02;
  const double coarse = MaxErrorAgainstClosedForm(config);
  config.fixed_step_s = 0.01;
  const double fine = MaxErrorAgainstClosedForm(config);
  EXPECT_LT(fine, 2e-7);
  EXPECT_NEAR(coarse / fine, 16.0, 3.0);  // halving h divides the error by 2^4
}

TEST(Simulator, ExponentialGrowthMatchesExp) {
  test::ExponentialGrowth growth(1.0);
  IntegratorConfig config;
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  Simulator simulator(growth, nullptr, config);
  simulator.AdvanceTo(1.0);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(1.0), 1e-8);
}

TEST(Simulator, DiscreteSystemMatchesPowersOfA) {
  // x[k+1] = a x[k]: a hold whose output, scaled by a, is its own input.
  constexpr double kA = 0.9, kPeriod = 0.1;
  DiagramBuilder builder;
  auto* hold = builder.AddSystem<ZeroOrderHold>(kPeriod, Eigen::VectorXd::Constant(1, 2.0));
  auto* gain = builder.AddSystem<Gain>(kA, 1);
  builder.Connect(*hold, *gain);
  builder.Connect(*gain, *hold);
  auto diagram = builder.Build("geometric");
  Simulator simulator(*diagram);
  double expected = 2.0;
  for (int k = 1; k <= 30; ++k) {
    // Updates at 0, T, ..., (k - 1) T: k of them.
    simulator.AdvanceTo(k * kPeriod - 0.5 * kPeriod);
    expected *= kA;
    EXPECT_EQ(simulator.get_context().get_discrete_state(0)[0], expected) << "k = " << k;
  }
  EXPECT_NEAR(simulator.get_context().get_discrete_state(0)[0], 2.0 * std::pow(kA, 30), 1e-14);  // closed form
}

TEST(Simulator, HybridClosedLoopMatchesStepByStepHandComputation) {
  // u = -(kp x + kd v) sampled every 50 ms and held; between samples the plant moves under a
  // constant force, which the closed form solves exactly.
  constexpr double kKp = 3.0, kKd = 0.8, kPeriod = 0.05;
  DiagramBuilder builder;
  auto* plant = builder.AddSystem<MassSpringDamper>(kMass, kStiffness, kDamping);
  auto* split = builder.AddSystem<Demultiplexer>(std::vector<int>{1, 1});
  auto* position_gain = builder.AddNamedSystem("kp", std::make_unique<Gain>(-kKp, 1));
  auto* velocity_gain = builder.AddNamedSystem("kd", std::make_unique<Gain>(-kKd, 1));
  auto* sum = builder.AddSystem<Adder>(2, 1);
  auto* hold = builder.AddSystem<ZeroOrderHold>(kPeriod, 1);
  builder.Connect(*plant, *split);
  builder.Connect(split->get_output_port(0), position_gain->get_input_port(0));
  builder.Connect(split->get_output_port(1), velocity_gain->get_input_port(0));
  builder.Connect(position_gain->get_output_port(0), sum->get_input_port(0));
  builder.Connect(velocity_gain->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *hold);
  builder.Connect(*hold, *plant);
  auto diagram = builder.Build("hybrid");
  auto context = diagram->CreateDefaultContext();
  diagram->GetMutableSubsystemContext(*plant, context.get()).SetContinuousState(Eigen::Vector2d(1.0, -0.5));
  IntegratorConfig config;
  config.relative_tolerance = 1e-11;
  config.absolute_tolerance = 1e-13;
  Simulator simulator(*diagram, std::move(context), config);

  Eigen::Vector2d state(1.0, -0.5);
  for (int k = 1; k <= 60; ++k) {
    const double force = -(kKp * state[0] + kKd * state[1]);
    state = test::MassSpringDamperSolution(kMass, kDamping, kStiffness, force, state[0], state[1], kPeriod);
    simulator.AdvanceTo(k * kPeriod);
    const auto simulated = diagram->GetSubsystemContext(*plant, simulator.get_context()).get_continuous_state();
    ASSERT_LT((simulated - state).cwiseAbs().maxCoeff(), 1e-8) << "step " << k;
  }
}

TEST(Simulator, PeriodicEventsFireExactlyOnScheduleWithoutDrift) {
  DiagramBuilder builder;
  auto* fast = builder.AddNamedSystem("fast", std::make_unique<Counter>(0.001));
  auto* slow = builder.AddNamedSystem("slow", std::make_unique<Counter>(0.05, 0.01));
  auto* log = builder.AddSystem<VectorLogSink>(1, 0.001, 10001);
  builder.Connect(*fast, *log);
  auto diagram = builder.Build("clocks");
  Simulator simulator(*diagram);
  simulator.AdvanceTo(10.0);
  const Context& context = simulator.get_context();
  EXPECT_EQ(diagram->GetSubsystemContext(*fast, context).get_discrete_state(0)[0], 10000.0);
  EXPECT_EQ(diagram->GetSubsystemContext(*slow, context).get_discrete_state(0)[0], 200.0);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 10200);
  // The slow events (10 ms + k 50 ms) coincide with fast ones up to rounding: one step each.
  EXPECT_EQ(simulator.get_statistics().steps, 10000);
  const VectorLog& samples = log->GetLog(diagram->GetSubsystemContext(*log, context));
  ASSERT_EQ(samples.num_samples(), 10001);  // t = 0 (at Initialize) ... 10 s
  for (int k = 0; k <= 10000; ++k) {
    // No drift: within rounding of k * 1 ms at every one of the 10,000 events.
    ASSERT_NEAR(samples.sample_times()[k], k * 0.001, 4e-16 * std::max(1.0, k * 0.001));
    // A publish at t sees the state before the updates due at t.
    ASSERT_EQ(samples.data()(0, k), k);
  }
}

TEST(Simulator, SimultaneousUpdatesReadThePreUpdateStateInAnyDeclarationOrder) {
  for (bool hold_first : {true, false}) {
    DiagramBuilder builder;
    ZeroOrderHold* hold = nullptr;
    Counter* counter = nullptr;
    if (hold_first) hold = builder.AddSystem<ZeroOrderHold>(0.005, 1);
    counter = builder.AddSystem<Counter>(0.001);
    if (!hold_first) hold = builder.AddSystem<ZeroOrderHold>(0.005, 1);
    builder.Connect(*counter, *hold);
    auto diagram = builder.Build("sampler");
    Simulator simulator(*diagram);
    simulator.AdvanceTo(0.006);
    // Updates at 0..5 ms: the counter reached 6; the hold sampled it at 5 ms, before its update.
    EXPECT_EQ(diagram->GetSubsystemContext(*counter, simulator.get_context()).get_discrete_state(0)[0], 6.0);
    EXPECT_EQ(diagram->GetSubsystemContext(*hold, simulator.get_context()).get_discrete_state(0)[0], 5.0);
  }
}

TEST(Simulator, ResetsTheIntegratorOnlyWhenWhatTheDerivativesSeeChanged) {
  auto run = [](bool random_force) {
    DiagramBuilder builder;
    const System* source = random_force ? static_cast<const System*>(builder.AddSystem<RandomSource>(
                                              RandomSource::Distribution::kGaussian, 1, 0.01))
                                        : builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Constant(1, kForce));
    auto* hold = builder.AddSystem<ZeroOrderHold>(0.001, 1);
    auto* plant = builder.AddSystem<MassSpringDamper>(kMass, kStiffness, kDamping);
    builder.AddSystem<Counter>(0.001);  // changes every update, seen by no derivative
    builder.Connect(*source, *hold);
    builder.Connect(*hold, *plant);
    auto diagram = builder.Build("plant");
    Simulator simulator(*diagram);
    simulator.AdvanceTo(1.0);
    return simulator.get_statistics().integrator_resets;
  };
  // Constant force: the hold changes once (zero to the force at t = 0), plus Initialize.
  EXPECT_EQ(run(false), 2);
  // A new random force every 10 ms reaches the hold 100 times in 1 s.
  EXPECT_EQ(run(true), 101);
}

TEST(Simulator, CvodeFailureNamesTheFlagAndTime) {
  ForcedPlant forced = MakeForcedPlant();
  IntegratorConfig config;
  config.max_steps_per_interval = 5;
  Simulator simulator(*forced.diagram, nullptr, config);
  EXPECT_THAT(
      [&] { simulator.AdvanceTo(100.0); },
      ThrowsMessage<std::runtime_error>(AllOf(HasSubstr("CVode failed with CV_TOO_MUCH_WORK"), HasSubstr("at t = "),
                                              HasSubstr("while integrating system 'forced'"))));
}

TEST(Simulator, NonFiniteDerivativeStopsTheRunWithItsTime) {
  for (IntegratorType type : {IntegratorType::kCvodeBdf, IntegratorType::kRungeKutta4}) {
    test::ExponentialGrowth growth(std::nan(""));
    IntegratorConfig config;
    config.type = type;
    Simulator simulator(growth, nullptr, config);
    EXPECT_THAT([&] { simulator.AdvanceTo(1.0); },
                ThrowsMessage<std::runtime_error>(
                    HasSubstr("the time derivative of continuous state 0 of system 'exponential' is nan at t = 0 s")));
  }
}

TEST(Simulator, MonitorSeesInitializeAndEveryStep) {
  DiagramBuilder builder;
  builder.AddSystem<Counter>(0.1);
  auto diagram = builder.Build("ticks");
  Simulator simulator(*diagram);
  std::vector<double> times;
  simulator.set_monitor([&](const Context& context) { times.push_back(context.get_time()); });
  simulator.AdvanceTo(0.35);
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.35}));  // 3 * 0.1 rounded to the nanosecond
  EXPECT_EQ(simulator.get_statistics().steps, 4);
}

TEST(Simulator, RejectsAnEndTimeInThePast) {
  test::ExponentialGrowth growth(1.0);
  Simulator simulator(growth);
  simulator.AdvanceTo(0.5);
  EXPECT_THAT([&] { simulator.AdvanceTo(0.25); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("lies before the current time 0.5 s")));
}

}  // namespace
}  // namespace rcdpr::systems
