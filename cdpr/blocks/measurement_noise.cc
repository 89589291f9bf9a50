#include "cdpr/blocks/measurement_noise.h"

#include <stdexcept>
#include <string>

#include "systems/framework/random_generator.h"

namespace rcdpr::cdpr {

MeasurementNoise::MeasurementNoise(const Eigen::Matrix<double, 6, 1>& sigmas, double sampling_period_s)
    : systems::LeafSystem("measurement_noise"), sigmas_(sigmas) {
  for (int i = 0; i < 6; ++i) {
    if (!(sigmas[i] >= 0.0)) {
      throw std::invalid_argument("MeasurementNoise: sigma " + std::to_string(i) + " must be >= 0, got " +
                                  std::to_string(sigmas[i]));
    }
  }
  DeclareVectorInputPort("pose", 3);
  DeclareVectorInputPort("velocity", 3);
  const int group = DeclareDiscreteState(6);
  DeclareScratch(systems::RandomGenerator());
  for (int channel = 0; channel < 2; ++channel) {
    DeclareVectorOutputPort(
        channel == 0 ? "measured_pose" : "measured_velocity", 3,
        [this, channel](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          CalcMeasured(context, channel, y);
        },
        systems::Prerequisites::Input(channel) | systems::Prerequisites::DiscreteState());
  }
  DeclarePeriodicDiscreteUpdate(sampling_period_s, sampling_period_s, group, &MeasurementNoise::Draw);
}

void MeasurementNoise::SetRandomState(systems::Context* context) const {
  context->get_mutable_scratch<systems::RandomGenerator>(0) = systems::RandomGenerator(context->get_random_seed());
  Draw(*context, context->get_mutable_discrete_state(0));
}

void MeasurementNoise::Draw(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> sample) const {
  auto& generator = context.get_mutable_scratch<systems::RandomGenerator>(0);
  for (int i = 0; i < 6; ++i) sample[i] = generator.Normal();
}

void MeasurementNoise::CalcMeasured(const systems::Context& context, int channel,
                                    Eigen::Ref<Eigen::VectorXd> measured) const {
  measured = get_input_port(channel).Eval(context);
  const auto sample = context.get_discrete_state(0).segment<3>(3 * channel);
  for (int i = 0; i < 3; ++i) {
    const double sigma = sigmas_[3 * channel + i];
    if (sigma > 0.0) measured[i] += sigma * sample[i];
  }
}

}  // namespace rcdpr::cdpr
