#pragma once

#include <string>

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// Which slider block a controller runs with (simulate's --sliders): its own, or another one in its
// slider slot, e.g. to see what a tension block does without reconfiguration.
enum class SliderSwap {
  kOwn,     // the controller's own slider block and start
  kFixed,   // sliders held at 0, starting there
  kPriors,  // the Ipopt priors, starting at the initial point
};

// "own", "fixed" or "prior"; throws std::invalid_argument otherwise.
SliderSwap ParseSliderSwap(const std::string& text);

// `controller` with its slider slot refilled as `swap` says (and its needs and start changed to
// match); kOwn returns it as it is. Building the result throws std::invalid_argument for a
// controller with one combined block, which has no slider slot to refill.
ControllerDefinition WithSliders(const ControllerDefinition& controller, SliderSwap swap);

}  // namespace rcdpr::experiments
