#pragma once

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace rcdpr::systems {

// Which ports Linearize differentiates and how far it steps.
struct LinearizeOptions {
  // Index of the input port whose value is u, or -1 for none (then B and D have no columns). Its
  // value in the operating point must be fixed (InputPort::FixValue); every other input port must
  // have a value too, which stays constant.
  int input_port = -1;
  // Index of the output port whose value is y, or -1 for none (then C and D have no rows).
  int output_port = -1;
  // Central-difference step for entry i of z = (x, u): h_i = max(relative_step * |z_i|,
  // minimum_step). The truncation error is O(h^2) and the rounding error O(eps / h); 1e-6 keeps
  // both near 1e-10 relative for well-scaled states (metres, radians, newtons). The floor makes
  // entries at zero step by minimum_step.
  double relative_step = 1e-6;
  double minimum_step = 1e-6;
};

// x' ~ A dx + B du, y ~ y0 + C dx + D du about the operating point (x0, u0).
struct LinearSystemMatrices {
  Eigen::MatrixXd A;  // n x n
  Eigen::MatrixXd B;  // n x m
  Eigen::MatrixXd C;  // p x n
  Eigen::MatrixXd D;  // p x m
};

// The Jacobians of the continuous dynamics x' = f(x, u) and of the output y = g(x, u) of `system`
// at `operating_point` (a root context of it: its time, continuous state x0, and the value u0
// fixed on options.input_port), by central finite differences: column i of [A B] is
// (f(z + h_i e_i) - f(z - h_i e_i)) / (2 h_i), likewise [C D] with g. Discrete state, parameters
// and the other inputs are held at their values in the context, which is left unchanged (the
// differences are taken in a clone). Throws std::invalid_argument for a system without continuous
// state, a context of another system or not a root, a port index out of range, or an input port
// without a value in the operating point.
LinearSystemMatrices Linearize(const System& system, const Context& operating_point,
                               const LinearizeOptions& options = {});

}  // namespace rcdpr::systems
