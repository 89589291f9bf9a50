#pragma once

#include "systems/framework/leaf_system.h"
#include "systems/primitives/vector_log.h"

namespace rcdpr::systems {

// Records its input with the time, into a VectorLog kept in the Context (scratch 0).
// Ports: input "data" (size n). With publish_period_s > 0 it samples at t = k * period (including
// t = 0 at Simulator::Initialize); with 0 it samples at every simulator step. `reserve_samples`
// pre-sizes the log so that recording does not allocate.
class VectorLogSink final : public LeafSystem {
 public:
  explicit VectorLogSink(int size, double publish_period_s = 0.0, int reserve_samples = 0);

  const VectorLog& GetLog(const Context& context) const;
  VectorLog& GetMutableLog(const Context& context) const;

 private:
  void Record(const Context& context) const;
};

}  // namespace rcdpr::systems
