#include "systems/plants/mass_spring_damper.h"

#include <sstream>
#include <stdexcept>

namespace rcdpr::systems {

MassSpringDamper::MassSpringDamper(double mass_kg, double stiffness_n_per_m, double damping_n_s_per_m)
    : LeafSystem("mass_spring_damper"),
      mass_kg_(mass_kg),
      stiffness_n_per_m_(stiffness_n_per_m),
      damping_n_s_per_m_(damping_n_s_per_m) {
  if (!(mass_kg > 0.0) || !(stiffness_n_per_m >= 0.0) || !(damping_n_s_per_m >= 0.0)) {
    std::ostringstream message;
    message << "MassSpringDamper: needs mass > 0 kg, stiffness >= 0 N/m and damping >= 0 N s/m; got " << mass_kg << ", "
            << stiffness_n_per_m << ", " << damping_n_s_per_m;
    throw std::invalid_argument(message.str());
  }
  DeclareVectorInputPort("force", 1);
  DeclareContinuousState(2);
  DeclareVectorOutputPort("state", 2, &MassSpringDamper::CalcState, Prerequisites::ContinuousState());
}

void MassSpringDamper::DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const {
  const auto x = context.get_continuous_state();
  const double force_n = get_input_port(0).Eval(context)[0];
  derivatives[0] = x[1];
  derivatives[1] = (force_n - damping_n_s_per_m_ * x[1] - stiffness_n_per_m_ * x[0]) / mass_kg_;
}

void MassSpringDamper::CalcState(const Context& context, Eigen::Ref<Eigen::VectorXd> state) const {
  state = context.get_continuous_state();
}

}  // namespace rcdpr::systems
