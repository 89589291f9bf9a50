#include "systems/primitives/zero_order_hold.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {
namespace {

// `size`, checked before a vector of it is made.
int CheckedHoldSize(int size) {
  if (size < 0) throw std::invalid_argument("ZeroOrderHold: size must be >= 0, got " + std::to_string(size));
  return size;
}

}  // namespace

ZeroOrderHold::ZeroOrderHold(double period_s, int size, double offset_s)
    : ZeroOrderHold(period_s, Eigen::VectorXd::Zero(CheckedHoldSize(size)), offset_s) {}

ZeroOrderHold::ZeroOrderHold(double period_s, const Eigen::VectorXd& initial_value, double offset_s)
    : LeafSystem("zero_order_hold"), period_s_(period_s) {
  const int size = static_cast<int>(initial_value.size());
  DeclareVectorInputPort("u", size);
  const int group = DeclareDiscreteState(initial_value);
  DeclareVectorOutputPort("y", size, &ZeroOrderHold::CalcOutput, Prerequisites::DiscreteState());
  DeclarePeriodicDiscreteUpdate(period_s, offset_s, group, &ZeroOrderHold::Sample);
}

void ZeroOrderHold::Sample(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  next = get_input_port(0).Eval(context);
}

void ZeroOrderHold::CalcOutput(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = context.get_discrete_state(0);
}

}  // namespace rcdpr::systems
