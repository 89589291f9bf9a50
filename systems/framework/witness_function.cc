#include "systems/framework/witness_function.h"

namespace rcdpr::systems {

bool WitnessTriggers(WitnessDirection direction, double value_at_start, double value_at_end) {
  const bool rises = value_at_start < 0.0 && value_at_end >= 0.0;
  const bool falls = value_at_start > 0.0 && value_at_end <= 0.0;
  switch (direction) {
    case WitnessDirection::kPositiveGoing: return rises;
    case WitnessDirection::kNegativeGoing: return falls;
    case WitnessDirection::kCrossesZero: return rises || falls;
  }
  return false;
}

}  // namespace rcdpr::systems
