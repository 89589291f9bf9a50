#include "systems/analysis/integrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rcdpr::systems {

void Integrator::EvalDerivatives(Context* context, double time_s, const Eigen::Ref<const Eigen::VectorXd>& state,
                                 Eigen::Ref<Eigen::VectorXd> derivatives) {
  context->SetTimeAndContinuousState(time_s, state);
  system_.CalcTimeDerivatives(*context, derivatives);
  ++num_derivative_evaluations_;
  for (Eigen::Index i = 0; i < derivatives.size(); ++i) {
    if (!std::isfinite(derivatives[i])) {
      std::ostringstream message;
      message.precision(17);
      message << "Integrator: the time derivative of continuous state " << i << " of system '" << system_.get_name()
              << "' is " << derivatives[i] << " at t = " << time_s << " s";
      throw std::runtime_error(message.str());
    }
  }
}

}  // namespace rcdpr::systems
