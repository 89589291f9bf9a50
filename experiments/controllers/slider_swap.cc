#include "experiments/controllers/slider_swap.h"

#include <stdexcept>

#include "experiments/controllers/controller_resources.h"

namespace rcdpr::experiments {

SliderSwap ParseSliderSwap(const std::string& text) {
  if (text == "own") return SliderSwap::kOwn;
  if (text == "fixed") return SliderSwap::kFixed;
  if (text == "prior") return SliderSwap::kPriors;
  throw std::invalid_argument("the sliders are own, fixed or prior, got '" + text + "'");
}

ControllerDefinition WithSliders(const ControllerDefinition& controller, SliderSwap swap) {
  if (swap == SliderSwap::kOwn) return controller;
  ControllerDefinition swapped = controller;
  const bool priors = swap == SliderSwap::kPriors;
  swapped.needs.slider_priors = controller.needs.slider_priors || priors;
  swapped.needs.slider_start = priors ? SliderStart::kInitialPoint : SliderStart::kZero;
  swapped.description += priors ? " (sliders: Ipopt priors)" : " (sliders: fixed at 0)";
  swapped.make_blocks = [original = controller.make_blocks, name = controller.name,
                         priors](const ControllerResources& resources) {
    cdpr::ControllerBlocks blocks = original(resources);
    if (blocks.combined != nullptr) {
      throw std::invalid_argument("controller '" + name +
                                  "' commands its sliders from one combined block: there is no slider slot to refill");
    }
    blocks.slider = priors ? resources.MakeSliderPriors() : resources.MakeFixedSliders();
    return blocks;
  };
  return swapped;
}

}  // namespace rcdpr::experiments
