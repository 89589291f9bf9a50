#include "systems/primitives/random_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "diagrams/diagram_builder.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/vector_log_sink.h"

namespace rcdpr::systems {
namespace {

Eigen::MatrixXd Samples(RandomSource::Distribution distribution, std::uint64_t seed, int count) {
  diagrams::DiagramBuilder builder;
  auto* source = builder.AddSystem<RandomSource>(distribution, 2, 0.01);
  auto* log = builder.AddSystem<VectorLogSink>(2, 0.01, count + 1);
  builder.Connect(*source, *log);
  auto diagram = builder.Build("sampled");
  Simulator simulator(*diagram);
  simulator.get_mutable_context().SetRandomSeed(seed);
  simulator.AdvanceTo(0.01 * (count - 1));
  return log->GetLog(diagram->GetSubsystemContext(*log, simulator.get_context())).data();
}

TEST(RandomSource, HasStateAndNoFeedthrough) {
  RandomSource source(RandomSource::Distribution::kUniform, 3, 0.1);
  EXPECT_EQ(source.num_input_ports(), 0);
  EXPECT_EQ(source.num_discrete_state_groups(), 1);
  EXPECT_EQ(source.get_output_port(0).size(), 3);
}

TEST(RandomSource, GaussianSamplesHaveUnitMomentsAndAreIndependentInTime) {
  const Eigen::MatrixXd samples = Samples(RandomSource::Distribution::kGaussian, 7, 20000);
  ASSERT_EQ(samples.cols(), 20000);
  const Eigen::VectorXd x = samples.row(0).transpose();
  const double mean = x.mean();
  const double variance = (x.array() - mean).square().mean();
  const double lag_one = ((x.head(x.size() - 1).array() - mean) * (x.tail(x.size() - 1).array() - mean)).mean();
  // Standard errors for n = 20000: mean 0.007, variance 0.01, correlation 0.007.
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(variance, 1.0, 0.05);
  EXPECT_NEAR(lag_one / variance, 0.0, 0.03);
}

TEST(RandomSource, UniformSamplesCoverTheUnitInterval) {
  const Eigen::MatrixXd samples = Samples(RandomSource::Distribution::kUniform, 3, 20000);
  EXPECT_GE(samples.minCoeff(), 0.0);
  EXPECT_LT(samples.maxCoeff(), 1.0);
  EXPECT_NEAR(samples.mean(), 0.5, 0.01);
  EXPECT_NEAR((samples.array() - 0.5).square().mean(), 1.0 / 12.0, 0.003);
}

TEST(RandomSource, SeedsReproduceAndDistinguish) {
  const auto a = Samples(RandomSource::Distribution::kGaussian, 11, 50);
  const auto b = Samples(RandomSource::Distribution::kGaussian, 11, 50);
  const auto c = Samples(RandomSource::Distribution::kGaussian, 12, 50);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

}  // namespace
}  // namespace rcdpr::systems
