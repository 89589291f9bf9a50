#pragma once

#include <vector>

#include "systems/framework/leaf_system.h"

namespace rcdpr::systems {

// Splits one vector into consecutive pieces. Ports: input "u" (the total size), outputs
// "y0".."y{m-1}" (the given sizes, direct feedthrough). Stateless.
class Demultiplexer final : public LeafSystem {
 public:
  explicit Demultiplexer(const std::vector<int>& output_sizes);
};

}  // namespace rcdpr::systems
