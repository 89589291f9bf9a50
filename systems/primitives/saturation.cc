#include "systems/primitives/saturation.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {

Saturation::Saturation(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
    : LeafSystem("saturation"), lower_(lower), upper_(upper) {
  if (lower.size() != upper.size()) {
    throw std::invalid_argument("Saturation: lower bound has size " + std::to_string(lower.size()) +
                                " but upper bound has size " + std::to_string(upper.size()));
  }
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      throw std::invalid_argument("Saturation: element " + std::to_string(i) + " needs lower <= upper, got " +
                                  std::to_string(lower[i]) + " and " + std::to_string(upper[i]));
    }
  }
  DeclareVectorInputPort("u", static_cast<int>(lower.size()));
  DeclareVectorOutputPort("y", static_cast<int>(lower.size()), &Saturation::CalcOutput, Prerequisites::Input(0));
}

void Saturation::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = get_input_port(0).Eval(context).cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace rcdpr::systems
