#include "learning/common/best_actor.h"

namespace rcdpr::learning {

void BestActor::Offer(EvaluationReport* evaluation, const Eigen::VectorXf& parameters) {
  if (has_best_ && !(evaluation->mean_return > best_return_)) return;
  has_best_ = true;
  best_return_ = evaluation->mean_return;
  parameters_ = parameters;
  evaluation->is_best = true;
}

void BestActor::WriteTo(BinaryWriter* writer) const {
  writer->WriteBool(has_best_);
  writer->WriteF64(best_return_);
  writer->WriteFloats(parameters_.data(), parameters_.size());
}

void BestActor::ReadFrom(BinaryReader* reader) {
  has_best_ = reader->ReadBool("best actor flag");
  best_return_ = reader->ReadF64("best evaluation return");
  reader->ReadFloats("best actor parameters", parameters_.data(), parameters_.size());
}

}  // namespace rcdpr::learning
