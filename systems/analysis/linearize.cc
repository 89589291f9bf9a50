#include "systems/analysis/linearize.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {
namespace {

void CheckArguments(const System& system, const Context& operating_point, const LinearizeOptions& options) {
  if (&operating_point.get_system() != &system || !operating_point.is_root()) {
    throw std::invalid_argument("Linearize: the operating point must be a root context of system '" +
                                system.get_name() + "', got a context of " + operating_point.DescribeSystem());
  }
  if (system.num_continuous_states() == 0) {
    throw std::invalid_argument("Linearize: system '" + system.get_name() +
                                "' has no continuous state, so no continuous dynamics to linearise");
  }
  if (options.input_port < -1 || options.input_port >= system.num_input_ports()) {
    throw std::invalid_argument("Linearize: input port index " + std::to_string(options.input_port) +
                                " out of range: system '" + system.get_name() + "' has " +
                                std::to_string(system.num_input_ports()) + " input ports (or -1 for none)");
  }
  if (options.output_port < -1 || options.output_port >= system.num_output_ports()) {
    throw std::invalid_argument("Linearize: output port index " + std::to_string(options.output_port) +
                                " out of range: system '" + system.get_name() + "' has " +
                                std::to_string(system.num_output_ports()) + " output ports (or -1 for none)");
  }
  if (!(options.relative_step > 0.0) || !(options.minimum_step > 0.0)) {
    throw std::invalid_argument("Linearize: relative_step and minimum_step must be positive, got " +
                                std::to_string(options.relative_step) + " and " + std::to_string(options.minimum_step));
  }
  for (int i = 0; i < system.num_input_ports(); ++i) {
    const InputPort& port = system.get_input_port(i);
    try {
      port.Eval(operating_point);
    } catch (const std::logic_error&) {
      throw std::invalid_argument("Linearize: " + port.Describe() +
                                  " has no value in the operating point; fix one with InputPort::FixValue");
    }
  }
}

double StepFor(double value, const LinearizeOptions& options) {
  return std::max(options.relative_step * std::abs(value), options.minimum_step);
}

}  // namespace

LinearSystemMatrices Linearize(const System& system, const Context& operating_point, const LinearizeOptions& options) {
  CheckArguments(system, operating_point, options);
  const int n = operating_point.num_continuous_states();
  const int m = options.input_port >= 0 ? system.get_input_port(options.input_port).size() : 0;
  const int p = options.output_port >= 0 ? system.get_output_port(options.output_port).size() : 0;
  const std::unique_ptr<Context> context = operating_point.Clone();
  const Eigen::VectorXd x0 = context->get_continuous_state();
  const Eigen::VectorXd u0 = m > 0 ? system.get_input_port(options.input_port).Eval(*context) : Eigen::VectorXd();

  // f and g at the state and input currently in the context.
  auto evaluate = [&](Eigen::VectorXd* f, Eigen::VectorXd* g) {
    system.CalcTimeDerivatives(*context, *f);
    if (p > 0) *g = system.get_output_port(options.output_port).Eval(*context);
  };
  Eigen::MatrixXd jacobian_f(n, n + m);  // [A B]
  Eigen::MatrixXd jacobian_g(p, n + m);  // [C D]
  Eigen::VectorXd f_plus(n), f_minus(n), g_plus(p), g_minus(p);
  // Column j perturbs z_j = x_j (j < n) or u_{j-n}, evaluates both sides, and restores it.
  for (int j = 0; j < n + m; ++j) {
    const bool is_state = j < n;
    const double z0 = is_state ? x0[j] : u0[j - n];
    const double h = StepFor(z0, options);
    // The difference of the two points as represented, not 2 h, so that rounding z0 +- h cancels.
    const double z_plus = z0 + h;
    const double z_minus = z0 - h;
    auto set = [&](double value) {
      if (is_state) {
        Eigen::VectorXd x = x0;
        x[j] = value;
        context->SetContinuousState(x);
      } else {
        Eigen::VectorXd u = u0;
        u[j - n] = value;
        system.get_input_port(options.input_port).FixValue(context.get(), u);
      }
    };
    set(z_plus);
    evaluate(&f_plus, &g_plus);
    set(z_minus);
    evaluate(&f_minus, &g_minus);
    set(z0);
    jacobian_f.col(j) = (f_plus - f_minus) / (z_plus - z_minus);
    jacobian_g.col(j) = (g_plus - g_minus) / (z_plus - z_minus);
  }
  return {jacobian_f.leftCols(n), jacobian_f.rightCols(m), jacobian_g.leftCols(n), jacobian_g.rightCols(m)};
}

}  // namespace rcdpr::systems
