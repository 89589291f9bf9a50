// Framework overhead, each figure next to the same arithmetic written by hand:
//  (a) Drake's PassThrough3: fix the input of a diagram of three cascaded pass-throughs of size 7
//      (which invalidates all three cached outputs) and evaluate its output;
//  (b) a closed-loop mass-spring-damper, PD control through a 1 ms zero-order hold, simulated for
//      10 s with RK4 at 1 ms through the Diagram and Simulator, and as a hand-written loop.
#include <benchmark/benchmark.h>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/pass_through.h"
#include "systems/primitives/zero_order_hold.h"

namespace rcdpr::systems {
namespace {

constexpr int kSize = 7;

void BM_PassThrough3Diagram(benchmark::State& state) {
  diagrams::DiagramBuilder builder;
  PassThrough* previous = nullptr;
  for (int i = 0; i < 3; ++i) {
    auto* stage = builder.AddNamedSystem("stage" + std::to_string(i), std::make_unique<PassThrough>(kSize));
    if (previous != nullptr) builder.Connect(*previous, *stage);
    if (i == 0) builder.ExportInput(stage->get_input_port(0), "u");
    if (i == 2) builder.ExportOutput(stage->get_output_port(0), "y");
    previous = stage;
  }
  auto diagram = builder.Build("pass_through3");
  auto context = diagram->CreateDefaultContext();
  Eigen::VectorXd input = Eigen::VectorXd::LinSpaced(kSize, 0.0, 1.0);
  const InputPort& in = diagram->get_input_port(0);
  const OutputPort& out = diagram->get_output_port(0);
  for (auto _ : state) {
    input[0] += 1.0;
    in.FixValue(context.get(), input);
    benchmark::DoNotOptimize(out.Eval(*context).data());
  }
}
BENCHMARK(BM_PassThrough3Diagram);

void BM_PassThrough3Hand(benchmark::State& state) {
  Eigen::VectorXd input = Eigen::VectorXd::LinSpaced(kSize, 0.0, 1.0);
  Eigen::VectorXd fixed(kSize), a(kSize), b(kSize), c(kSize);
  for (auto _ : state) {
    input[0] += 1.0;
    fixed = input;
    benchmark::ClobberMemory();
    a = fixed;
    b = a;
    c = b;
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(BM_PassThrough3Hand);

constexpr double kMass = 1.0, kStiffness = 4.0, kDamping = 0.4, kKp = 3.0, kKd = 0.8;
constexpr double kStep = 1e-3, kDuration = 10.0;

void BM_ClosedLoopDiagramRk4(benchmark::State& state) {
  diagrams::DiagramBuilder builder;
  auto* plant = builder.AddSystem<MassSpringDamper>(kMass, kStiffness, kDamping);
  auto* split = builder.AddSystem<Demultiplexer>(std::vector<int>{1, 1});
  auto* kp = builder.AddNamedSystem("kp", std::make_unique<Gain>(-kKp, 1));
  auto* kd = builder.AddNamedSystem("kd", std::make_unique<Gain>(-kKd, 1));
  auto* sum = builder.AddSystem<Adder>(2, 1);
  auto* hold = builder.AddSystem<ZeroOrderHold>(kStep, 1);
  builder.Connect(*plant, *split);
  builder.Connect(split->get_output_port(0), kp->get_input_port(0));
  builder.Connect(split->get_output_port(1), kd->get_input_port(0));
  builder.Connect(kp->get_output_port(0), sum->get_input_port(0));
  builder.Connect(kd->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *hold);
  builder.Connect(*hold, *plant);
  auto diagram = builder.Build("closed_loop");
  IntegratorConfig config;
  config.type = IntegratorType::kRungeKutta4;
  config.fixed_step_s = kStep;
  for (auto _ : state) {
    state.PauseTiming();
    auto context = diagram->CreateDefaultContext();
    context->SetContinuousState(Eigen::Vector2d(1.0, 0.0));
    Simulator simulator(*diagram, std::move(context), config);
    simulator.Initialize();
    state.ResumeTiming();
    simulator.AdvanceTo(kDuration);
    benchmark::DoNotOptimize(simulator.get_context().get_continuous_state().data());
  }
}
BENCHMARK(BM_ClosedLoopDiagramRk4)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopHandRk4(benchmark::State& state) {
  auto derivative = [](const Eigen::Vector2d& x, double force) {
    return Eigen::Vector2d(x[1], (force - kDamping * x[1] - kStiffness * x[0]) / kMass);
  };
  for (auto _ : state) {
    Eigen::Vector2d x(1.0, 0.0);
    const long steps = static_cast<long>(kDuration / kStep + 0.5);
    for (long k = 0; k < steps; ++k) {
      const double force = -(kKp * x[0] + kKd * x[1]);
      const Eigen::Vector2d k1 = derivative(x, force);
      const Eigen::Vector2d k2 = derivative(x + 0.5 * kStep * k1, force);
      const Eigen::Vector2d k3 = derivative(x + 0.5 * kStep * k2, force);
      const Eigen::Vector2d k4 = derivative(x + kStep * k3, force);
      x += (kStep / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_ClosedLoopHandRk4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rcdpr::systems

BENCHMARK_MAIN();
