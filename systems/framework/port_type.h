#pragma once

#include <string>

#include "systems/framework/abstract_value.h"

namespace rcdpr::systems::internal {

// "a vector of size 3" or "an abstract T": how ports describe what they carry in messages.
inline std::string DescribePortType(const AbstractValue* abstract_model, int size) {
  return abstract_model != nullptr ? "an abstract " + abstract_model->TypeName()
                                   : "a vector of size " + std::to_string(size);
}

}  // namespace rcdpr::systems::internal
