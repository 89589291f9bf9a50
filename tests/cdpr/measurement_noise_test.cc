#include "cdpr/blocks/measurement_noise.h"

#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"

namespace rcdpr::cdpr {
namespace {

TEST(MeasurementNoise, SampleMomentsMatchTheSigmasOnAHundredThousandSamples) {
  Eigen::Matrix<double, 6, 1> sigmas;
  sigmas << 1e-3, 2e-3, 1e-3, 5e-3, 5e-3, 1e-2;
  MeasurementNoise noise(sigmas, 0.05);
  systems::Simulator simulator(noise);
  systems::Context& context = simulator.get_mutable_context();
  context.SetRandomSeed(5);
  const Eigen::Vector3d pose(0.4, 0.5, 0.1), velocity(0.01, -0.02, 0.3);
  noise.get_input_port(0).FixValue(&context, pose);
  noise.get_input_port(1).FixValue(&context, velocity);
  constexpr int kSamples = 100000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sum_squares = sum;
  for (int k = 0; k < kSamples; ++k) {
    simulator.AdvanceTo(0.05 * k + 0.01);
    Eigen::Matrix<double, 6, 1> error;
    error.head<3>() = noise.get_output_port(0).Eval(context) - pose;
    error.tail<3>() = noise.get_output_port(1).Eval(context) - velocity;
    sum += error;
    sum_squares += error.cwiseProduct(error);
  }
  const Eigen::Matrix<double, 6, 1> mean = sum / kSamples;
  const Eigen::Matrix<double, 6, 1> variance = sum_squares / kSamples - mean.cwiseProduct(mean);
  for (int i = 0; i < 6; ++i) {
    // Standard errors: sigma / sqrt(n) for the mean, sigma^2 sqrt(2 / n) for the variance.
    EXPECT_NEAR(mean[i], 0.0, 4.0 * sigmas[i] / std::sqrt(kSamples)) << "channel " << i;
    EXPECT_NEAR(variance[i] / (sigmas[i] * sigmas[i]), 1.0, 4.0 * std::sqrt(2.0 / kSamples)) << "channel " << i;
  }
}

TEST(MeasurementNoise, ZeroSigmaIsAnExactPassThrough) {
  MeasurementNoise noise(Eigen::Matrix<double, 6, 1>::Zero(), 0.05);
  systems::Simulator simulator(noise);
  systems::Context& context = simulator.get_mutable_context();
  const Eigen::Vector3d pose(0.1234567890123, 0.5, -0.25), velocity(1e-17, -3.0, 0.5);
  noise.get_input_port(0).FixValue(&context, pose);
  noise.get_input_port(1).FixValue(&context, velocity);
  for (int k = 0; k < 10; ++k) {
    simulator.AdvanceTo(0.05 * k + 0.01);
    EXPECT_EQ(noise.get_output_port(0).Eval(context), pose);
    EXPECT_EQ(noise.get_output_port(1).Eval(context), velocity);
  }
}

TEST(MeasurementNoise, IsSeededPerContext) {
  Eigen::Matrix<double, 6, 1> sigmas = Eigen::Matrix<double, 6, 1>::Constant(1e-3);
  MeasurementNoise noise(sigmas, 0.05);
  auto measure = [&](std::uint64_t seed) {
    auto context = noise.CreateDefaultContext();
    context->SetRandomSeed(seed);
    noise.get_input_port(0).FixValue(context.get(), Eigen::Vector3d::Zero());
    return Eigen::Vector3d(noise.get_output_port(0).Eval(*context));
  };
  EXPECT_EQ(measure(1), measure(1));
  EXPECT_NE(measure(1), measure(2));
}

}  // namespace
}  // namespace rcdpr::cdpr
