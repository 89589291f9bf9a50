#include "systems/primitives/multiplexer.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

Multiplexer::Multiplexer(const std::vector<int>& input_sizes) : LeafSystem("multiplexer") {
  if (input_sizes.empty()) throw std::invalid_argument("Multiplexer: needs at least one input size");
  for (std::size_t i = 0; i < input_sizes.size(); ++i) {
    if (input_sizes[i] < 1) {
      throw std::invalid_argument("Multiplexer: input " + std::to_string(i) + " needs a size >= 1, got " +
                                  std::to_string(input_sizes[i]));
    }
    DeclareVectorInputPort("u" + std::to_string(i), input_sizes[i]);
  }
  DeclareVectorOutputPort("y", std::accumulate(input_sizes.begin(), input_sizes.end(), 0), &Multiplexer::CalcOutput,
                          Prerequisites::AllInputs());
}

void Multiplexer::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  Eigen::Index offset = 0;
  for (int i = 0; i < num_input_ports(); ++i) {
    const Eigen::VectorXd& u = get_input_port(i).Eval(context);
    y.segment(offset, u.size()) = u;
    offset += u.size();
  }
}

}  // namespace rcdpr::systems
