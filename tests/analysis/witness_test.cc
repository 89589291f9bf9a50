// Witness functions (zero-crossing events) against closed forms, with each integrator.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cdpr/blocks/input_replay.h"
#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/leaf_system.h"
#include "systems/framework/witness_function.h"
#include "systems/primitives/zero_order_hold.h"
#include "tests/test_utilities/counting_system.h"

namespace rcdpr::systems {
namespace {

using cdpr::InputReplay;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kGravity = 9.81;

// A point mass in free flight, x'' = -g, from (x0, v0). Its witnesses record the times they
// triggered at (scratch 0, one list per witness) and the height there (scratch 1).
// `directions` gives one witness x - height_m per entry.
class Projectile final : public LeafSystem {
 public:
  Projectile(double x0_m, double v0_m_per_s, double height_m, const std::vector<WitnessDirection>& directions)
      : LeafSystem("projectile") {
    DeclareContinuousState(Eigen::Vector2d(x0_m, v0_m_per_s));
    DeclareScratch(std::vector<std::vector<double>>(directions.size()));
    DeclareScratch(std::vector<double>{});
    for (std::size_t i = 0; i < directions.size(); ++i) {
      DeclareWitnessFunction(
          "height_" + std::to_string(i), directions[i],
          [height_m](const Context& context) { return context.get_continuous_state()[0] - height_m; },
          [i](const Context& context) {
            context.get_mutable_scratch<std::vector<std::vector<double>>>(0)[i].push_back(context.get_time());
            context.get_mutable_scratch<std::vector<double>>(1).push_back(context.get_continuous_state()[0]);
          });
    }
  }
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    derivatives << context.get_continuous_state()[1], -kGravity;
  }
  static const std::vector<double>& Times(const Context& context, int witness) {
    return context.get_scratch<std::vector<std::vector<double>>>(0)[witness];
  }
  static const std::vector<double>& Heights(const Context& context) {
    return context.get_scratch<std::vector<double>>(1);
  }
};

// A thermostat: x' = -k x + q m, the heater m (discrete group 0, 0 or 1) switched off by a
// positive-going witness x - x_high and on by a negative-going x - x_low, both updating group 0.
// The updates record the time they ran at (scratch 0): the time of the crossing.
class Thermostat final : public LeafSystem {
 public:
  static constexpr double kRate = 1.0, kHeat = 3.0, kLow = 0.8, kHigh = 1.2, kStart = 1.0;

  Thermostat() : LeafSystem("thermostat") {
    DeclareContinuousState(Eigen::VectorXd::Constant(1, kStart));
    const int mode = DeclareDiscreteState(Eigen::VectorXd::Ones(1));
    DeclareScratch(std::vector<double>{});
    auto switch_to = [](double heater) {
      return [heater](const Context& context, Eigen::Ref<Eigen::VectorXd> next) {
        next[0] = heater;
        context.get_mutable_scratch<std::vector<double>>(0).push_back(context.get_time());
      };
    };
    DeclareWitnessFunction(
        "too_hot", WitnessDirection::kPositiveGoing,
        [](const Context& context) { return context.get_continuous_state()[0] - kHigh; }, mode, switch_to(0.0));
    DeclareWitnessFunction(
        "too_cold", WitnessDirection::kNegativeGoing,
        [](const Context& context) { return context.get_continuous_state()[0] - kLow; }, mode, switch_to(1.0));
  }
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    derivatives[0] = -kRate * context.get_continuous_state()[0] + kHeat * context.get_discrete_state(0)[0];
  }
  static const std::vector<double>& SwitchTimes(const Context& context) {
    return context.get_scratch<std::vector<double>>(0);
  }

  // The switch times of the exponential solution: heating from x0 towards q / k until x_high,
  // then cooling towards 0 until x_low, and so on.
  static std::vector<double> ClosedFormSwitchTimes(double end_time_s) {
    const double equilibrium = kHeat / kRate;
    const double heat_up = std::log((equilibrium - kLow) / (equilibrium - kHigh)) / kRate;
    const double cool_down = std::log(kHigh / kLow) / kRate;
    std::vector<double> times{std::log((equilibrium - kStart) / (equilibrium - kHigh)) / kRate};
    for (bool heating = false; times.back() < end_time_s; heating = !heating) {
      times.push_back(times.back() + (heating ? heat_up : cool_down));
    }
    times.pop_back();
    return times;
  }
};

// Counts the crossings of t = switch_time_s (discrete group 0, n <- n + 1 at each; output "n"),
// to observe when a pending witness update runs.
class TimeSwitch final : public LeafSystem {
 public:
  explicit TimeSwitch(double switch_time_s) : LeafSystem("time_switch") {
    const int count = DeclareDiscreteState(1);
    DeclareVectorOutputPort(
        "n", 1, [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0); },
        Prerequisites::DiscreteState());
    DeclareWitnessFunction(
        "at_switch_time", WitnessDirection::kPositiveGoing,
        [switch_time_s](const Context& context) { return context.get_time() - switch_time_s; }, count,
        [](const Context&, Eigen::Ref<Eigen::VectorXd> next) { next[0] += 1.0; });
  }
};

struct IntegratorCase {
  const char* name;
  IntegratorType type;
};

void PrintTo(const IntegratorCase& integrator, std::ostream* os) { *os << integrator.name; }

const IntegratorCase kIntegrators[] = {{"CvodeBdf", IntegratorType::kCvodeBdf},
                                       {"CvodeAdams", IntegratorType::kCvodeAdams},
                                       {"RungeKutta4", IntegratorType::kRungeKutta4}};

IntegratorConfig AccurateConfig(IntegratorType type) {
  IntegratorConfig config;
  config.type = type;
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  config.fixed_step_s = 1e-3;
  return config;
}

// How far a crossing found with `type` may be from the closed form: CVODE's solution error at its
// tolerances, or RK4's bisection bracket (RK4 is exact for the projectile's quadratic; the
// thermostat's exponential adds an error of order h^4 that is far smaller).
double CrossingTimeBound(IntegratorType type) { return type == IntegratorType::kRungeKutta4 ? 1e-10 + 1e-14 : 1e-8; }

class WitnessWithEachIntegrator : public ::testing::TestWithParam<IntegratorCase> {};

TEST_P(WitnessWithEachIntegrator, FallingMassReachesTheGroundAtTheClosedFormTime) {
  constexpr double kHeight = 1.0;
  const Projectile projectile(kHeight, 0.0, 0.0, {WitnessDirection::kNegativeGoing});
  Simulator simulator(projectile, nullptr, AccurateConfig(GetParam().type));
  simulator.AdvanceTo(1.0);
  const std::vector<double>& times = Projectile::Times(simulator.get_context(), 0);
  ASSERT_EQ(times.size(), 1u);
  const double exact_s = std::sqrt(2.0 * kHeight / kGravity);
  EXPECT_NEAR(times[0], exact_s, CrossingTimeBound(GetParam().type));
  if (GetParam().type == IntegratorType::kRungeKutta4) {
    // The step ends at the bracket's right end: just after the crossing.
    EXPECT_GE(times[0], exact_s - 1e-15);
  }
  // There the witness has its new sign.
  EXPECT_LE(Projectile::Heights(simulator.get_context())[0], 0.0);
  EXPECT_EQ(simulator.get_statistics().witness_events, 1);
  // The run goes on after the crossing, to the end time, and the mass keeps falling.
  EXPECT_EQ(simulator.get_context().get_time(), 1.0);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], kHeight - 0.5 * kGravity, 1e-8);
}

TEST_P(WitnessWithEachIntegrator, ThermostatSwitchesAtTheExponentialsCrossingTimes) {
  constexpr double kEnd = 2.0;
  const Thermostat thermostat;
  Simulator simulator(thermostat, nullptr, AccurateConfig(GetParam().type));
  simulator.AdvanceTo(kEnd);
  const std::vector<double> expected = Thermostat::ClosedFormSwitchTimes(kEnd);
  const std::vector<double>& switches = Thermostat::SwitchTimes(simulator.get_context());
  ASSERT_EQ(expected.size(), 7u);
  ASSERT_EQ(switches.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    // A switch late by up to the bound starts the next phase that much later: the errors add up.
    EXPECT_NEAR(switches[k], expected[k], static_cast<double>(k + 1) * CrossingTimeBound(GetParam().type))
        << "switch " << k;
  }
  // Seven crossings, each a discrete update; heating after an odd number of switches.
  EXPECT_EQ(simulator.get_statistics().witness_events, 7);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 7);
  EXPECT_EQ(simulator.get_context().get_discrete_state(0)[0], 0.0);
  // Each switch changes what the derivatives see: the integrator restarts there.
  EXPECT_EQ(simulator.get_statistics().integrator_resets, 8);
  // Cooling since the last switch, from x_high: x = x_high exp(-k (t - t_last)).
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0],
              Thermostat::kHigh * std::exp(-Thermostat::kRate * (kEnd - expected.back())), 1e-7);
}

TEST_P(WitnessWithEachIntegrator, EachDirectionFiresOnlyOnItsCrossings) {
  // Thrown up from 0 at 5 m/s through the height 1 m: up at t1, down at t2.
  constexpr double kSpeed = 5.0, kHeight = 1.0;
  const Projectile projectile(
      0.0, kSpeed, kHeight,
      {WitnessDirection::kPositiveGoing, WitnessDirection::kNegativeGoing, WitnessDirection::kCrossesZero});
  Simulator simulator(projectile, nullptr, AccurateConfig(GetParam().type));
  simulator.AdvanceTo(1.2);
  const double root = std::sqrt(kSpeed * kSpeed - 2.0 * kGravity * kHeight);
  const double up_s = (kSpeed - root) / kGravity, down_s = (kSpeed + root) / kGravity;
  const Context& context = simulator.get_context();
  const double bound = CrossingTimeBound(GetParam().type);
  ASSERT_EQ(Projectile::Times(context, 0).size(), 1u);
  EXPECT_NEAR(Projectile::Times(context, 0)[0], up_s, bound);
  ASSERT_EQ(Projectile::Times(context, 1).size(), 1u);
  EXPECT_NEAR(Projectile::Times(context, 1)[0], down_s, bound);
  ASSERT_EQ(Projectile::Times(context, 2).size(), 2u);
  EXPECT_NEAR(Projectile::Times(context, 2)[0], up_s, bound);
  EXPECT_NEAR(Projectile::Times(context, 2)[1], down_s, bound);
  // Both witnesses of a crossing trigger at the same step end.
  EXPECT_EQ(Projectile::Times(context, 2)[0], Projectile::Times(context, 0)[0]);
  EXPECT_EQ(Projectile::Times(context, 2)[1], Projectile::Times(context, 1)[0]);
  EXPECT_EQ(simulator.get_statistics().witness_events, 4);
}

TEST_P(WitnessWithEachIntegrator, AdvancingInPiecesMatchesAdvancingAtOnce) {
  const Thermostat thermostat;
  Simulator at_once(thermostat, nullptr, AccurateConfig(GetParam().type));
  at_once.AdvanceTo(2.0);
  Simulator in_pieces(thermostat, nullptr, AccurateConfig(GetParam().type));
  // Ends at and around the first crossings among arbitrary ones.
  const std::vector<double> expected = Thermostat::ClosedFormSwitchTimes(2.0);
  for (double t : {0.05, expected[0], expected[0] + 1e-7, 0.3, expected[1], 0.9, 1.3333, 2.0}) in_pieces.AdvanceTo(t);
  EXPECT_EQ(in_pieces.get_statistics().witness_events, at_once.get_statistics().witness_events);
  EXPECT_EQ(in_pieces.get_context().get_discrete_state(0), at_once.get_context().get_discrete_state(0));
  EXPECT_NEAR(in_pieces.get_context().get_continuous_state()[0], at_once.get_context().get_continuous_state()[0], 1e-8);
  const std::vector<double>& pieces = Thermostat::SwitchTimes(in_pieces.get_context());
  const std::vector<double>& once = Thermostat::SwitchTimes(at_once.get_context());
  ASSERT_EQ(pieces.size(), once.size());
  for (std::size_t k = 0; k < once.size(); ++k) EXPECT_NEAR(pieces[k], once[k], 1e-8) << "switch " << k;
}

TEST_P(WitnessWithEachIntegrator, ADiscreteJumpOverZeroIsNoCrossing) {
  // x = e^t against a threshold that a periodic update moves: from 100 to 1 at 0.2 s (x - 1 jumps
  // from negative to positive between steps: no crossing), then to 2 at 0.4 s (x - 2 < 0 again;
  // crosses at ln 2). The threshold reaches no derivative, so nothing resets the integrator: CVODE
  // must search from the witness's new value.
  struct ThresholdWatcher final : LeafSystem {
    ThresholdWatcher() : LeafSystem("threshold") {
      DeclareVectorInputPort("x", 1);
      const int threshold = DeclareDiscreteState(Eigen::VectorXd::Constant(1, 100.0));
      DeclareScratch(std::vector<double>{});
      DeclarePeriodicDiscreteUpdate(0.2, 0.2, threshold, [](const Context& context, Eigen::Ref<Eigen::VectorXd> next) {
        next[0] = context.get_time() < 0.3 ? 1.0 : 2.0;
      });
      DeclareWitnessFunction(
          "above", WitnessDirection::kPositiveGoing,
          [this](const Context& context) {
            return get_input_port(0).Eval(context)[0] - context.get_discrete_state(0)[0];
          },
          [](const Context& context) {
            context.get_mutable_scratch<std::vector<double>>(0).push_back(context.get_time());
          });
    }
  };
  diagrams::DiagramBuilder builder;
  const auto* growth = builder.AddSystem<test::ExponentialGrowth>(1.0);
  const auto* watcher = builder.AddSystem<ThresholdWatcher>();
  builder.Connect(*growth, *watcher);
  auto diagram = builder.Build("watched_growth");
  Simulator simulator(*diagram, nullptr, AccurateConfig(GetParam().type));
  simulator.AdvanceTo(1.0);
  const auto& times =
      diagram->GetSubsystemContext(*watcher, simulator.get_context()).get_scratch<std::vector<double>>(0);
  ASSERT_EQ(times.size(), 1u);
  EXPECT_NEAR(times[0], std::log(2.0), CrossingTimeBound(GetParam().type));
}

INSTANTIATE_TEST_SUITE_P(AllIntegrators, WitnessWithEachIntegrator, ::testing::ValuesIn(kIntegrators),
                         [](const auto& info) { return info.param.name; });

TEST(WitnessFunction, TriggeringRuleFollowsDrake) {
  using D = WitnessDirection;
  EXPECT_TRUE(WitnessTriggers(D::kPositiveGoing, -1.0, 0.0));
  EXPECT_TRUE(WitnessTriggers(D::kPositiveGoing, -1.0, 2.0));
  EXPECT_FALSE(WitnessTriggers(D::kPositiveGoing, 0.0, 1.0));  // from zero: not a crossing
  EXPECT_FALSE(WitnessTriggers(D::kPositiveGoing, 1.0, -1.0));
  EXPECT_FALSE(WitnessTriggers(D::kPositiveGoing, -2.0, -1.0));
  EXPECT_TRUE(WitnessTriggers(D::kNegativeGoing, 1.0, 0.0));
  EXPECT_TRUE(WitnessTriggers(D::kNegativeGoing, 1.0, -2.0));
  EXPECT_FALSE(WitnessTriggers(D::kNegativeGoing, 0.0, -1.0));
  EXPECT_FALSE(WitnessTriggers(D::kNegativeGoing, -1.0, 1.0));
  EXPECT_TRUE(WitnessTriggers(D::kCrossesZero, -1.0, 0.0));
  EXPECT_TRUE(WitnessTriggers(D::kCrossesZero, 1.0, 0.0));
  EXPECT_FALSE(WitnessTriggers(D::kCrossesZero, 0.0, 0.0));
  EXPECT_FALSE(WitnessTriggers(D::kCrossesZero, 1.0, 2.0));
}

// A replay alone has no continuous state: the simulator finds its switches by bisection on time.
TEST(WitnessFunction, WithoutContinuousStateSwitchesAtTimesOffAnyGrid) {
  Eigen::VectorXd times(4);
  times << 0.0, 0.0123, 0.0371, 0.05;
  Eigen::MatrixXd commands(4, 8);
  for (int r = 0; r < 4; ++r) commands.row(r).setConstant(r + 1.0);
  const InputReplay replay(times, commands);
  Simulator simulator(replay);
  std::vector<double> step_ends;
  simulator.set_monitor([&](const Context& context) { step_ends.push_back(context.get_time()); });
  const OutputPort& tensions = replay.GetOutputPort("tension_command");
  for (int row = 1; row < 4; ++row) {
    simulator.AdvanceTo(times[row] - 1e-9);
    EXPECT_EQ(tensions.Eval(simulator.get_context())[0], row) << "just before t = " << times[row];
    simulator.AdvanceTo(times[row] + 1e-9);
    EXPECT_EQ(tensions.Eval(simulator.get_context())[0], row + 1.0) << "just after t = " << times[row];
    // A step ended at the switch, within the tolerance after it.
    const double switch_s = step_ends[step_ends.size() - 2];
    EXPECT_GE(switch_s, times[row]);
    EXPECT_LE(switch_s - times[row], IntegratorConfig{}.witness_time_tolerance_s);
  }
  simulator.AdvanceTo(10.0);
  EXPECT_EQ(tensions.Eval(simulator.get_context())[0], 4.0);
  EXPECT_EQ(simulator.get_statistics().witness_events, 3);
}

TEST(WitnessFunction, EndTimeAtTheCrossingLeavesTheUpdatePendingUntilTheNextAdvance) {
  for (bool continuous : {false, true}) {
    diagrams::DiagramBuilder builder;
    const auto* time_switch = builder.AddSystem<TimeSwitch>(0.25);
    if (continuous) builder.AddSystem<Projectile>(1.0, 0.0, -100.0, std::vector<WitnessDirection>{});
    auto diagram = builder.Build("switch");
    Simulator simulator(*diagram);
    auto count = [&] {
      return diagram->GetSubsystemContext(*time_switch, simulator.get_context()).get_discrete_state(0)[0];
    };
    simulator.AdvanceTo(0.25);
    // The crossing is the end time: the step ends there, before the update, as at an event time.
    EXPECT_EQ(simulator.get_context().get_time(), 0.25);
    EXPECT_EQ(simulator.get_statistics().witness_events, 1);
    EXPECT_EQ(count(), 0.0);
    simulator.AdvanceTo(0.25);  // the same instant: nothing runs
    EXPECT_EQ(count(), 0.0);
    simulator.AdvanceTo(0.5);
    EXPECT_EQ(count(), 1.0);

    // Initialize drops a pending update; from the crossing time the witness is zero, not a crossing.
    simulator.get_mutable_context().SetTime(0.0);
    simulator.get_mutable_context().SetDiscreteState(0, Eigen::VectorXd::Zero(1));
    simulator.Initialize();
    simulator.AdvanceTo(0.25);
    simulator.Initialize();
    simulator.AdvanceTo(1.0);
    EXPECT_EQ(count(), 0.0) << (continuous ? "with" : "without") << " continuous state";
  }
}

TEST(WitnessFunction, UpdatesRunWithThePeriodicUpdatesOfTheirInstant) {
  // A switch at 0.25 s and a 50 ms zero-order hold sampling its count: at 0.25 s both updates read
  // the state from before either, so the hold samples 0 there and 1 at 0.3 s.
  diagrams::DiagramBuilder builder;
  const auto* time_switch = builder.AddSystem<TimeSwitch>(0.25);
  const auto* hold = builder.AddSystem<ZeroOrderHold>(0.05, 1);
  builder.Connect(*time_switch, *hold);
  auto diagram = builder.Build("sampled_switch");
  Simulator simulator(*diagram);
  auto held = [&] { return diagram->GetSubsystemContext(*hold, simulator.get_context()).get_discrete_state(0)[0]; };
  simulator.AdvanceTo(0.26);
  EXPECT_EQ(diagram->GetSubsystemContext(*time_switch, simulator.get_context()).get_discrete_state(0)[0], 1.0);
  EXPECT_EQ(held(), 0.0);
  simulator.AdvanceTo(0.31);
  EXPECT_EQ(held(), 1.0);
  // The crossing fell on the hold's event time: one step end, not two.
  EXPECT_EQ(simulator.get_statistics().steps, 8);
}

TEST(WitnessFunction, WitnessesOfOneGroupTriggeringTogetherRunInDeclarationOrder) {
  struct TwoSwitches final : LeafSystem {
    TwoSwitches() : LeafSystem("two_switches") {
      const int group = DeclareDiscreteState(1);
      const auto at_half = [](const Context& context) { return context.get_time() - 0.5; };
      DeclareWitnessFunction("add_one", WitnessDirection::kPositiveGoing, at_half, group,
                             [](const Context&, Eigen::Ref<Eigen::VectorXd> next) { next[0] += 1.0; });
      DeclareWitnessFunction("times_ten", WitnessDirection::kPositiveGoing, at_half, group,
                             [](const Context&, Eigen::Ref<Eigen::VectorXd> next) { next[0] *= 10.0; });
    }
  };
  const TwoSwitches two;
  Simulator simulator(two);
  simulator.AdvanceTo(1.0);
  EXPECT_EQ(simulator.get_context().get_discrete_state(0)[0], 10.0);  // (0 + 1) * 10
  EXPECT_EQ(simulator.get_statistics().witness_events, 2);
}

TEST(WitnessFunction, ReportsANonFiniteValueWithItsName) {
  struct Broken final : LeafSystem {
    Broken() : LeafSystem("broken") {
      DeclareWitnessFunction(
          "nan_after_start", WitnessDirection::kCrossesZero,
          [](const Context& context) { return context.get_time() > 0.0 ? std::nan("") : 1.0; }, [](const Context&) {});
    }
  };
  const Broken broken;
  Simulator simulator(broken);
  EXPECT_THAT(
      [&] { simulator.AdvanceTo(1.0); },
      ThrowsMessage<std::runtime_error>(HasSubstr("witness 'nan_after_start' of system 'broken' is nan at t = 1 s")));
}

// Exposes the declarations to the test.
class Declarer final : public LeafSystem {
 public:
  Declarer() : LeafSystem("declarer") { DeclareDiscreteState(1); }
  using LeafSystem::DeclareDiscreteState;
  using LeafSystem::DeclareInitializationDiscreteUpdate;
  using LeafSystem::DeclarePeriodicDiscreteUpdate;
  using LeafSystem::DeclareWitnessFunction;
};

TEST(WitnessFunction, DeclarationErrorsNameTheSystemAndWitness) {
  const auto calc = [](const Context&) { return 1.0; };
  const auto publish = [](const Context&) {};
  const auto update = [](const Context&, Eigen::Ref<Eigen::VectorXd>) {};
  const auto kUp = WitnessDirection::kPositiveGoing;
  auto throws_invalid = [](auto declare, const std::string& message) {
    Declarer declarer;
    EXPECT_THAT([&] { declare(declarer); }, ThrowsMessage<std::invalid_argument>(HasSubstr(message))) << message;
  };
  auto throws_logic = [](auto declare, const std::string& message) {
    Declarer declarer;
    EXPECT_THAT([&] { declare(declarer); }, ThrowsMessage<std::logic_error>(HasSubstr(message))) << message;
  };
  throws_invalid([&](Declarer& d) { d.DeclareWitnessFunction("", kUp, calc, publish); },
                 "LeafSystem::DeclareWitnessFunction: system 'declarer' gave a witness without a name");
  throws_invalid([&](Declarer& d) { d.DeclareWitnessFunction("w", kUp, nullptr, publish); },
                 "witness 'w' of system 'declarer' has no calc function");
  throws_invalid([&](Declarer& d) { d.DeclareWitnessFunction("w", kUp, calc, PublishCallback()); },
                 "witness 'w' of system 'declarer' has no publish callback");
  throws_invalid([&](Declarer& d) { d.DeclareWitnessFunction("w", kUp, calc, 0, DiscreteUpdateCallback()); },
                 "witness 'w' of system 'declarer' has no update callback");
  throws_invalid([&](Declarer& d) { d.DeclareWitnessFunction("w", kUp, calc, 1, update); },
                 "witness 'w' of system 'declarer' updates discrete group 1, but the system has 1 discrete state "
                 "groups");
  throws_logic(
      [&](Declarer& d) {
        d.DeclareWitnessFunction("w", kUp, calc, publish);
        d.DeclareWitnessFunction("w", kUp, calc, 0, update);
      },
      "system 'declarer' already has a witness named 'w'");
  throws_logic(
      [&](Declarer& d) {
        d.DeclarePeriodicDiscreteUpdate(0.1, 0.0, 0, update);
        d.DeclareWitnessFunction("w", kUp, calc, 0, update);
      },
      "witness 'w' of system 'declarer' updates discrete group 0, which a periodic discrete update already updates");
  throws_logic(
      [&](Declarer& d) {
        d.DeclareWitnessFunction("w", kUp, calc, 0, update);
        d.DeclarePeriodicDiscreteUpdate(0.1, 0.0, 0, update);
      },
      "discrete group 0 of system 'declarer' is updated by witness 'w'");
  throws_invalid([&](Declarer& d) { d.DeclareInitializationDiscreteUpdate(-1, update); },
                 "LeafSystem::DeclareInitializationDiscreteUpdate: the initialization update of system 'declarer' "
                 "updates discrete group -1");
  throws_invalid([&](Declarer& d) { d.DeclareInitializationDiscreteUpdate(0, nullptr); },
                 "system 'declarer' gave no update callback");
  throws_logic(
      [&](Declarer& d) {
        d.DeclareInitializationDiscreteUpdate(0, update);
        d.DeclareInitializationDiscreteUpdate(0, update);
      },
      "discrete group 0 of system 'declarer' already has an initialization update");
  // Several witnesses may update one group, and a witness group may have an initialization update.
  Declarer declarer;
  declarer.DeclareWitnessFunction("a", kUp, calc, 0, update);
  declarer.DeclareWitnessFunction("b", kUp, calc, 0, update);
  declarer.DeclareInitializationDiscreteUpdate(0, update);
  EXPECT_EQ(declarer.witness_functions().size(), 2u);
}

TEST(WitnessFunction, SimulatorRejectsABadTimeTolerance) {
  const Declarer declarer;
  IntegratorConfig config;
  config.witness_time_tolerance_s = 0.0;
  EXPECT_THAT([&] { Simulator(declarer, nullptr, config); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the witness time tolerance must be finite and > 0 s")));
}

}  // namespace
}  // namespace rcdpr::systems
