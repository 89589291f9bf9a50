#include "systems/primitives/vector_log_sink.h"

#include <stdexcept>
#include <string>

namespace rcdpr::systems {

VectorLogSink::VectorLogSink(int size, double publish_period_s, int reserve_samples) : LeafSystem("log") {
  if (!(publish_period_s >= 0.0)) {
    throw std::invalid_argument("VectorLogSink: the publish period must be >= 0 s, got " +
                                std::to_string(publish_period_s));
  }
  DeclareVectorInputPort("data", size);
  DeclareScratch(VectorLog(size, reserve_samples));
  auto record = [this](const Context& context) { Record(context); };
  if (publish_period_s > 0.0) {
    DeclarePeriodicPublish(publish_period_s, 0.0, record);
  } else {
    DeclarePerStepPublish(record);
  }
}

const VectorLog& VectorLogSink::GetLog(const Context& context) const {
  ValidateContext(context, "VectorLogSink::GetLog");
  return context.get_scratch<VectorLog>(0);
}

VectorLog& VectorLogSink::GetMutableLog(const Context& context) const {
  ValidateContext(context, "VectorLogSink::GetMutableLog");
  return context.get_mutable_scratch<VectorLog>(0);
}

void VectorLogSink::Record(const Context& context) const {
  context.get_mutable_scratch<VectorLog>(0).AddSample(context.get_time(), get_input_port(0).Eval(context));
}

}  // namespace rcdpr::systems
