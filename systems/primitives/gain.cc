#include "systems/primitives/gain.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {
namespace {

// `size`, checked before a vector of it is made (a negative one made std::bad_alloc).
int CheckedGainSize(int size) {
  if (size < 0) throw std::invalid_argument("Gain: size must be >= 0, got " + std::to_string(size));
  return size;
}

}  // namespace

Gain::Gain(double k, int size) : Gain(Eigen::VectorXd::Constant(CheckedGainSize(size), k)) {}

Gain::Gain(const Eigen::VectorXd& k) : LeafSystem("gain"), k_(k) {
  DeclareVectorInputPort("u", static_cast<int>(k.size()));
  DeclareVectorOutputPort("y", static_cast<int>(k.size()), &Gain::CalcOutput, Prerequisites::Input(0));
}

void Gain::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = k_.cwiseProduct(get_input_port(0).Eval(context));
}

}  // namespace rcdpr::systems
