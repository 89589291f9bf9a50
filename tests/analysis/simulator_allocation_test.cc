// Steady-state stepping allocates nothing, as Drake's simulator_limit_malloc_test checks.
#include <gtest/gtest.h>

#include "cdpr/blocks/input_replay.h"
#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/random_source.h"
#include "systems/primitives/vector_log_sink.h"
#include "systems/primitives/zero_order_hold.h"
#include "tests/test_utilities/allocation_counter.h"

namespace rcdpr::systems {
namespace {

using cdpr::InputReplay;

// A plant under noisy sampled state feedback: u = first element of hold(gain .* x + noise), the
// hold at 1 ms, the noise redrawn every 10 ms, the plant state logged at every step.
// Counts the sign changes of its input's first element (a publish witness; count in scratch 0).
class ZeroCrossingCounter final : public LeafSystem {
 public:
  ZeroCrossingCounter() : LeafSystem("zero_crossings") {
    DeclareVectorInputPort("x", 2);
    DeclareScratch(0L);
    DeclareWitnessFunction(
        "sign_change", WitnessDirection::kCrossesZero,
        [this](const Context& context) { return get_input_port(0).Eval(context)[0]; },
        [](const Context& context) { ++context.get_mutable_scratch<long>(0); });
  }
};

std::unique_ptr<diagrams::Diagram> MakeLoop(bool with_witnesses) {
  diagrams::DiagramBuilder builder;
  auto* plant = builder.AddSystem<MassSpringDamper>(1.0, 4.0, 0.4);
  auto* gain = builder.AddSystem<Gain>(Eigen::Vector2d(-0.5, -0.2));
  auto* noise = builder.AddSystem<RandomSource>(RandomSource::Distribution::kGaussian, 2, 0.01);
  auto* sum = builder.AddSystem<Adder>(2, 2);
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.001, 2);
  auto* split = builder.AddSystem<Demultiplexer>(std::vector<int>{1, 1});
  auto* log = builder.AddSystem<VectorLogSink>(2, 0.0, 10000);
  builder.Connect(*plant, *gain);
  builder.Connect(gain->get_output_port(0), sum->get_input_port(0));
  builder.Connect(noise->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *hold);
  builder.Connect(*hold, *split);
  builder.Connect(split->get_output_port(0), plant->get_input_port(0));
  builder.Connect(*plant, *log);
  if (with_witnesses) {
    // A state witness that publishes, and a replay switching every 7.3 ms (time witnesses with a
    // discrete update, seen by no derivative).
    auto* crossings = builder.AddSystem<ZeroCrossingCounter>();
    builder.Connect(*plant, *crossings);
    const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(300, 0.0, 299 * 0.0073);
    builder.AddSystem<InputReplay>(times, Eigen::MatrixXd::Random(300, 8));
  }
  return builder.Build("loop");
}

class SimulatorAllocation : public ::testing::TestWithParam<IntegratorType> {};

TEST_P(SimulatorAllocation, SteadyStateAdvanceToDoesNotAllocate) {
  for (bool with_witnesses : {false, true}) {
    auto diagram = MakeLoop(with_witnesses);
    IntegratorConfig config;
    config.type = GetParam();
    Simulator simulator(*diagram, nullptr, config);
    simulator.AdvanceTo(0.5);  // warm up: first-time setup may allocate
    const long witness_events_before = simulator.get_statistics().witness_events;
    int64_t allocations = 0;
    {
      const test::AllocationCounter counter;
      simulator.AdvanceTo(1.5);
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << (with_witnesses ? "with" : "without") << " witnesses";
    EXPECT_GT(simulator.get_statistics().steps, 1000);
    // About 137 replay switches in the second, and the plant's oscillation crossing zero.
    if (with_witnesses) {
      EXPECT_GT(simulator.get_statistics().witness_events - witness_events_before, 130);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllIntegrators, SimulatorAllocation,
                         ::testing::Values(IntegratorType::kCvodeBdf, IntegratorType::kCvodeAdams,
                                           IntegratorType::kRungeKutta4),
                         [](const auto& info) {
                           switch (info.param) {
                             case IntegratorType::kCvodeBdf: return "CvodeBdf";
                             case IntegratorType::kCvodeAdams: return "CvodeAdams";
                             default: return "RungeKutta4";
                           }
                         });

}  // namespace
}  // namespace rcdpr::systems
