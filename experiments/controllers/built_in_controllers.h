#pragma once

#include "experiments/controllers/controller_registry.h"

namespace rcdpr::experiments {

// The controllers rcdpr knows: pi0-pi4 and the baselines, as registrations (the files are those
// of examples/policies/, written by rcdpr train),
//   pi0  Ipopt priors + computed torque (the model-based reference)      sliders from the initial point
//   pi1  pi_tau: A_tau (tau.policy) with the sliders fixed at 0          sliders at 0
//   pi2  pi_{ls,tau}: A_{ls,tau} (end-to-end.policy) as one block          initial point
//   pi3  dpi_tau o dpi*_ls: dA_tau (tension-priors.policy) on the priors   initial point
//   pi4  dpi_tau o dpi_ls: dA_tau (tension-slider.policy) on dA_ls (slider.policy)   initial point
// the model-based baselines of pi1's and pi4's cost, pi0's tension law on their sliders,
//   computed-torque   computed torque with the sliders fixed at 0 (simulate's default)   sliders at 0
//   ct-integral       the same with integral action on the pose error (built for a robot
//                     unlike its model: cdpr/controllers/integral_computed_torque_controller.h)
//   ct-slider-agent   computed torque on dA_ls (slider.policy)                           initial point
// the learned tensions of pi1 and pi4 trained on randomised robots (domain randomisation,
// examples/config/randomized.yaml), not in the default comparison,
//   pi1-dr   A_tau (tau-dr.policy) with the sliders fixed at 0                      sliders at 0
//   pi4-dr   dA_tau (tension-slider-dr.policy) on dA_ls (slider.policy)              initial point
// and "lqr", not in the default comparison: the discrete LQR tracking controller on the wrench
// model with the tension distribution after it, on pi0's priors
// (cdpr/controllers/lqr_tracking_controller.h). Add your own with Register; the registry's
// order is the comparison's.
ControllerRegistry BuiltInControllers();

}  // namespace rcdpr::experiments
