// Builds against the installed rcdpr package: simulates e^t and checks the result.
#include <cmath>
#include <cstdio>

#include "systems/analysis/simulator.h"
#include "systems/framework/leaf_system.h"

namespace {

class Growth final : public rcdpr::systems::LeafSystem {
 public:
  Growth() : LeafSystem("growth") { DeclareContinuousState(Eigen::VectorXd::Ones(1)); }
  void DoCalcTimeDerivatives(const rcdpr::systems::Context& context,
                             Eigen::Ref<Eigen::VectorXd> derivatives) const override {
    derivatives = context.get_continuous_state();
  }
};

}  // namespace

int main() {
  Growth growth;
  rcdpr::systems::Simulator simulator(growth);
  simulator.AdvanceTo(1.0);
  const double x = simulator.get_context().get_continuous_state()[0];
  std::printf("x(1) = %.9f, e = %.9f\n", x, std::exp(1.0));
  return std::abs(x - std::exp(1.0)) < 1e-4 ? 0 : 1;
}
