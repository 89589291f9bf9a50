#include "cdpr/blocks/slider_clamp.h"

#include <sstream>
#include <stdexcept>

#include "cdpr/model/cdpr_parameters.h"

namespace rcdpr::cdpr {

SliderClamp::SliderClamp(double period_s, double speed_min_m_per_s, double speed_max_m_per_s, double travel_min_m,
                         double travel_max_m)
    : systems::LeafSystem("slider_clamp"),
      min_step_m_(speed_min_m_per_s * period_s),
      max_step_m_(speed_max_m_per_s * period_s),
      travel_min_m_(travel_min_m),
      travel_max_m_(travel_max_m) {
  if (!(speed_min_m_per_s <= 0.0 && speed_max_m_per_s >= 0.0 && travel_min_m <= travel_max_m)) {
    std::ostringstream message;
    message << "SliderClamp: needs v_min <= 0 <= v_max and travel min <= max; got v in [" << speed_min_m_per_s << ", "
            << speed_max_m_per_s << "] m/s and travel [" << travel_min_m << ", " << travel_max_m << "] m";
    throw std::invalid_argument(message.str());
  }
  DeclareVectorInputPort("commanded", kNumCables);
  const int group = DeclareDiscreteState(kNumCables);
  DeclareVectorOutputPort(
      "realized", kNumCables,
      [](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_discrete_state(0); },
      systems::Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, group, &SliderClamp::Step);
}

void SliderClamp::SetPositions(systems::Context* context, const Eigen::Vector4d& positions_m) const {
  ValidateContext(*context, "SliderClamp::SetPositions");
  context->SetDiscreteState(0, positions_m);
}

void SliderClamp::Step(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> realized) const {
  const Eigen::Vector4d commanded = get_input_port(0).Eval(context).cwiseMax(travel_min_m_).cwiseMin(travel_max_m_);
  const Eigen::Vector4d current = realized;
  realized.head<4>() = current + (commanded - current).cwiseMax(min_step_m_).cwiseMin(max_step_m_);
}

}  // namespace rcdpr::cdpr
