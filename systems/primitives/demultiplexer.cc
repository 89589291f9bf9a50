#include "systems/primitives/demultiplexer.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

Demultiplexer::Demultiplexer(const std::vector<int>& output_sizes) : LeafSystem("demultiplexer") {
  if (output_sizes.empty()) throw std::invalid_argument("Demultiplexer: needs at least one output size");
  DeclareVectorInputPort("u", std::accumulate(output_sizes.begin(), output_sizes.end(), 0));
  int offset = 0;
  for (std::size_t i = 0; i < output_sizes.size(); ++i) {
    const int size = output_sizes[i];
    if (size < 1) {
      throw std::invalid_argument("Demultiplexer: output " + std::to_string(i) + " needs a size >= 1, got " +
                                  std::to_string(size));
    }
    DeclareVectorOutputPort(
        "y" + std::to_string(i), size,
        [this, offset, size](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
          y = get_input_port(0).Eval(context).segment(offset, size);
        },
        Prerequisites::Input(0));
    offset += size;
  }
}

}  // namespace rcdpr::systems
