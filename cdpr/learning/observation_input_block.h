#pragma once

#include <string>

#include "cdpr/learning/observation.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// The base of blocks that read the raw signals of the observation from the closed loop. Ports:
// inputs "measured_pose", "measured_velocity", "desired_pose", "desired_velocity" (3 each),
// "realized_tensions", "realized_sliders" (4 each), as input ports 0-5, and for the feed-forward
// variant "desired_acceleration" (3) as input port 6.
class ObservationInputBlock : public systems::LeafSystem {
 protected:
  ObservationInputBlock(std::string name, ObservationVariant variant);

  ObservationInputs ReadObservationInputs(const systems::Context& context) const;

 private:
  ObservationVariant variant_;
};

}  // namespace rcdpr::cdpr
