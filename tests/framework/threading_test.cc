// One const System simulated in many Contexts at once, from different threads.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/random_source.h"
#include "systems/primitives/vector_log_sink.h"

namespace rcdpr::systems {
namespace {

// A mass-spring-damper pushed by a random force sampled every 10 ms, its state logged every 50 ms.
struct NoisyPlant {
  std::unique_ptr<diagrams::Diagram> diagram;
  const VectorLogSink* log;
};

NoisyPlant MakeNoisyPlant() {
  diagrams::DiagramBuilder builder;
  auto* noise = builder.AddSystem<RandomSource>(RandomSource::Distribution::kGaussian, 1, 0.01);
  auto* plant = builder.AddSystem<MassSpringDamper>(1.0, 4.0, 0.5);
  auto* log = builder.AddSystem<VectorLogSink>(2, 0.05);
  builder.Connect(*noise, *plant);
  builder.Connect(*plant, *log);
  return {builder.Build("noisy_plant"), log};
}

Eigen::MatrixXd SimulateLog(const NoisyPlant& model, std::uint64_t seed) {
  Simulator simulator(*model.diagram);
  simulator.get_mutable_context().SetRandomSeed(seed);
  simulator.AdvanceTo(2.0);
  const Context& log_context = model.diagram->GetSubsystemContext(*model.log, simulator.get_context());
  return model.log->GetLog(log_context).data();
}

TEST(Threading, ContextsOnThreadsMatchSerialRunsBitForBit) {
  const NoisyPlant model = MakeNoisyPlant();
  constexpr int kRuns = 6;
  std::vector<Eigen::MatrixXd> serial(kRuns), parallel(kRuns);
  for (int i = 0; i < kRuns; ++i) serial[i] = SimulateLog(model, 100 + i);
  std::vector<std::thread> threads;
  for (int i = 0; i < kRuns; ++i) threads.emplace_back([&, i] { parallel[i] = SimulateLog(model, 100 + i); });
  for (auto& thread : threads) thread.join();
  for (int i = 0; i < kRuns; ++i) {
    ASSERT_EQ(serial[i].cols(), 41);
    EXPECT_TRUE(serial[i] == parallel[i]) << "run " << i;
  }
  EXPECT_FALSE(serial[0] == serial[1]) << "different seeds must give different noise";
}

}  // namespace
}  // namespace rcdpr::systems
