#include "systems/primitives/adder.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {

Adder::Adder(int num_inputs, int size) : LeafSystem("adder") {
  if (num_inputs < 1) throw std::invalid_argument("Adder: needs at least one input, got " + std::to_string(num_inputs));
  for (int i = 0; i < num_inputs; ++i) DeclareVectorInputPort("u" + std::to_string(i), size);
  DeclareVectorOutputPort("sum", size, &Adder::CalcSum, Prerequisites::AllInputs());
}

void Adder::CalcSum(const Context& context, Eigen::Ref<Eigen::VectorXd> sum) const {
  sum = get_input_port(0).Eval(context);
  for (int i = 1; i < num_input_ports(); ++i) sum += get_input_port(i).Eval(context);
}

}  // namespace rcdpr::systems
