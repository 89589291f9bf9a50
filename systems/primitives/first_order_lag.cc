#include "systems/primitives/first_order_lag.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::systems {

FirstOrderLag::FirstOrderLag(double time_constant_s, const Eigen::VectorXd& initial_value)
    : LeafSystem("first_order_lag"), time_constant_s_(time_constant_s) {
  if (!(time_constant_s > 0.0) || !std::isfinite(time_constant_s)) {
    throw std::invalid_argument("FirstOrderLag: the time constant must be a finite time > 0 s");
  }
  const int size = static_cast<int>(initial_value.size());
  DeclareVectorInputPort("u", size);
  DeclareContinuousState(initial_value);
  DeclareVectorOutputPort(
      "y", size, [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) { y = context.get_continuous_state(); },
      Prerequisites::ContinuousState());
}

void FirstOrderLag::DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const {
  derivatives = (get_input_port(0).Eval(context) - context.get_continuous_state()) / time_constant_s_;
}

}  // namespace rcdpr::systems
