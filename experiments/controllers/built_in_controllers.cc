#include "experiments/controllers/built_in_controllers.h"

#include "cdpr/controllers/lqr_tracking_controller.h"
#include "experiments/controllers/controller_resources.h"

namespace rcdpr::experiments {

using cdpr::Agent;

ControllerRegistry BuiltInControllers() {
  ControllerRegistry registry;
  registry.Register({"pi0",
                     "Ipopt priors + computed torque (model-based reference)",
                     {{}, true, SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeSliderPriors();
                       blocks.tension = r.MakeComputedTorque();
                       return blocks;
                     }});
  registry.Register({"pi1",
                     "pi_tau: tensions only, sliders fixed at 0",
                     {{{"tau.policy", Agent::kTau}}, false, SliderStart::kZero},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = r.MakePolicyBlock("tau.policy", "tau_policy");
                       return blocks;
                     }});
  registry.Register({"pi2",
                     "pi_{ls,tau}: end-to-end",
                     {{{"end-to-end.policy", Agent::kEndToEnd}}, false, SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.combined = r.MakePolicyBlock("end-to-end.policy", "end_to_end_policy");
                       return blocks;
                     }});
  registry.Register({"pi3",
                     "dpi_tau o dpi*_ls: tension agent on the Ipopt priors",
                     {{{"tension-priors.policy", Agent::kTension}}, true, SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeSliderPriors();
                       blocks.tension = r.MakePolicyBlock("tension-priors.policy", "tension_policy");
                       return blocks;
                     }});
  registry.Register({"pi4",
                     "dpi_tau o dpi_ls: tension agent on the slider agent",
                     {{{"slider.policy", Agent::kSlider}, {"tension-slider.policy", Agent::kTension}},
                      false,
                      SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakePolicyBlock("slider.policy", "slider_policy");
                       blocks.tension = r.MakePolicyBlock("tension-slider.policy", "tension_policy");
                       return blocks;
                     }});
  // The model-based controllers of pi1's and pi4's cost: pi0's tension law where those policies put
  // their learned tensions, on the same sliders.
  registry.Register({"computed-torque",
                     "computed torque with the sliders fixed at 0 (pi1's sliders)",
                     {{}, false, SliderStart::kZero},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = r.MakeComputedTorque();
                       return blocks;
                     }});
  // Built for a robot unlike its model: computed torque with integral action, at pi1's sliders.
  registry.Register({"ct-integral",
                     "computed torque with integral action, sliders fixed at 0",
                     {{}, false, SliderStart::kZero},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = r.MakeIntegralComputedTorque();
                       return blocks;
                     }});
  registry.Register({"ct-slider-agent",
                     "computed torque on the slider agent dA_ls (pi4's sliders)",
                     {{{"slider.policy", Agent::kSlider}}, false, SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakePolicyBlock("slider.policy", "slider_policy");
                       blocks.tension = r.MakeComputedTorque();
                       return blocks;
                     }});
  // The students of DAgger (rcdpr train --teacher, docs/imitation.md): tension policies that learned
  // computed torque's tensions in pi1's, pi3's and pi4's slots, on the feed-forward observation.
  registry.Register({"pi1-dagger",
                     "pi1's slot by DAgger from computed torque (sliders fixed at 0)",
                     {{{"tau-dagger.policy", Agent::kTau}}, false, SliderStart::kZero},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = r.MakePolicyBlock("tau-dagger.policy", "tau_policy");
                       return blocks;
                     }});
  // pi1-dagger fine-tuned by TD3 on eq. (9)'s return, anchored to the student (rcdpr train
  // --init-policy, learning.fine_tuning).
  registry.Register({"pi1-finetuned",
                     "pi1-dagger fine-tuned by TD3 (anchored to it), sliders fixed at 0",
                     {{{"tau-finetuned.policy", Agent::kTau}}, false, SliderStart::kZero},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = r.MakePolicyBlock("tau-finetuned.policy", "tau_policy");
                       return blocks;
                     }});
  registry.Register({"pi3-dagger",
                     "pi3's slot by DAgger from pi0 (on the Ipopt priors)",
                     {{{"tension-priors-dagger.policy", Agent::kTension}}, true, SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeSliderPriors();
                       blocks.tension = r.MakePolicyBlock("tension-priors-dagger.policy", "tension_policy");
                       return blocks;
                     }});
  registry.Register({"pi4-dagger",
                     "pi4's slot by DAgger from ct-slider-agent (on the slider agent)",
                     {{{"slider.policy", Agent::kSlider}, {"tension-slider-dagger.policy", Agent::kTension}},
                      false,
                      SliderStart::kInitialPoint},
                     [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakePolicyBlock("slider.policy", "slider_policy");
                       blocks.tension = r.MakePolicyBlock("tension-slider-dagger.policy", "tension_policy");
                       return blocks;
                     }});
  // pi1 and pi4 with tension agents trained on randomised robots (examples/config/randomized.yaml):
  // their own controllers, in robustness studies by default, not in compare's table.
  ControllerDefinition pi1_dr{"pi1-dr",
                              "pi_tau trained on randomised robots, sliders fixed at 0",
                              {{{"tau-dr.policy", Agent::kTau}}, false, SliderStart::kZero},
                              [](const ControllerResources& r) {
                                cdpr::ControllerBlocks blocks;
                                blocks.slider = r.MakeFixedSliders();
                                blocks.tension = r.MakePolicyBlock("tau-dr.policy", "tau_policy");
                                return blocks;
                              }};
  pi1_dr.compared_by_default = false;
  registry.Register(std::move(pi1_dr));
  ControllerDefinition pi4_dr{"pi4-dr",
                              "dpi_tau trained on randomised robots, on the slider agent",
                              {{{"slider.policy", Agent::kSlider}, {"tension-slider-dr.policy", Agent::kTension}},
                               false,
                               SliderStart::kInitialPoint},
                              [](const ControllerResources& r) {
                                cdpr::ControllerBlocks blocks;
                                blocks.slider = r.MakePolicyBlock("slider.policy", "slider_policy");
                                blocks.tension = r.MakePolicyBlock("tension-slider-dr.policy", "tension_policy");
                                return blocks;
                              }};
  pi4_dr.compared_by_default = false;
  registry.Register(std::move(pi4_dr));
  // pi0 with its computed torque swapped for the tracking LQR: same sliders, same distribution.
  ControllerDefinition lqr{"lqr",
                           "Ipopt priors + tracking LQR (sampled-data gain, Bryson weights)",
                           {{}, true, SliderStart::kInitialPoint},
                           [](const ControllerResources& r) {
                             cdpr::ControllerBlocks blocks;
                             blocks.slider = r.MakeSliderPriors();
                             blocks.tension = std::make_unique<cdpr::LqrTrackingController>(
                                 r.model(), cdpr::LqrTrackingWeights{}, r.control_period_s());
                             return blocks;
                           }};
  lqr.compared_by_default = false;
  registry.Register(std::move(lqr));
  return registry;
}

}  // namespace rcdpr::experiments
