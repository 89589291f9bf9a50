// A small closed loop built from framework blocks: a mass-spring-damper (m = 1 kg, k = 4 N/m,
// c = 0.4 N s/m) under PD control u = kp (x_ref - x) - kd v, sampled and held every 50 ms, driven
// from rest to x_ref = 0.5 m. Prints the diagram in GraphViz and the logged state.
#include "systems/plants/mass_spring_damper.h"

#include <cstdio>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/vector_log_sink.h"
#include "systems/primitives/zero_order_hold.h"

using namespace rcdpr;

int main() {
  constexpr double kReference = 0.5, kKp = 20.0, kKd = 6.0;
  diagrams::DiagramBuilder builder;
  auto* plant = builder.AddSystem<systems::MassSpringDamper>(1.0, 4.0, 0.4);
  auto* split = builder.AddSystem<systems::Demultiplexer>(std::vector<int>{1, 1});
  auto* kp = builder.AddNamedSystem("kp", std::make_unique<systems::Gain>(-kKp, 1));
  auto* kd = builder.AddNamedSystem("kd", std::make_unique<systems::Gain>(-kKd, 1));
  auto* set_point = builder.AddNamedSystem(
      "kp_x_ref", std::make_unique<systems::ConstantVectorSource>(Eigen::VectorXd::Constant(1, kKp * kReference)));
  auto* sum = builder.AddSystem<systems::Adder>(3, 1);
  auto* hold = builder.AddSystem<systems::ZeroOrderHold>(0.05, 1);
  auto* log = builder.AddSystem<systems::VectorLogSink>(2, 0.5);
  builder.Connect(*plant, *split);
  builder.Connect(split->get_output_port(0), kp->get_input_port(0));
  builder.Connect(split->get_output_port(1), kd->get_input_port(0));
  builder.Connect(set_point->get_output_port(0), sum->get_input_port(0));
  builder.Connect(kp->get_output_port(0), sum->get_input_port(1));
  builder.Connect(kd->get_output_port(0), sum->get_input_port(2));
  builder.Connect(*sum, *hold);
  builder.Connect(*hold, *plant);
  builder.Connect(*plant, *log);
  auto diagram = builder.Build("mass_spring_damper_loop");
  std::printf("%s\n", diagram->GetGraphvizString().c_str());

  systems::Simulator simulator(*diagram);
  simulator.AdvanceTo(5.0);
  const systems::VectorLog& samples = log->GetLog(diagram->GetSubsystemContext(*log, simulator.get_context()));
  std::printf("%8s %12s %12s\n", "t [s]", "x [m]", "v [m/s]");
  for (int k = 0; k < samples.num_samples(); ++k) {
    std::printf("%8.2f %12.6f %12.6f\n", samples.sample_times()[k], samples.data()(0, k), samples.data()(1, k));
  }
  const auto& statistics = simulator.get_statistics();
  std::printf("steady state expected at kp x_ref / (k + kp) = %.6f m\n", kKp * kReference / (4.0 + kKp));
  std::printf("%ld steps, %ld integrator steps, %ld derivative evaluations, %ld discrete updates\n", statistics.steps,
              statistics.integrator_steps, statistics.derivative_evaluations, statistics.discrete_updates);
  return 0;
}
