#include "learning/networks/adam.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "learning/common/scoped_flush_denormals.h"

namespace rcdpr::learning {

Adam::Adam(int num_parameters, const Options& options) : options_(options) {
  if (num_parameters <= 0) {
    throw std::invalid_argument("Adam::Adam: number of parameters must be positive (got " +
                                std::to_string(num_parameters) + ")");
  }
  if (!(options.learning_rate > 0.0) || !(options.beta1 >= 0.0 && options.beta1 < 1.0) ||
      !(options.beta2 >= 0.0 && options.beta2 < 1.0) || !(options.epsilon > 0.0)) {
    throw std::invalid_argument(
        "Adam::Adam: invalid options (expected learning_rate > 0, 0 <= beta1, beta2 < 1, "
        "epsilon > 0, got learning_rate " +
        std::to_string(options.learning_rate) + ", beta1 " + std::to_string(options.beta1) + ", beta2 " +
        std::to_string(options.beta2) + ", epsilon " + std::to_string(options.epsilon) + ")");
  }
  m_ = Eigen::VectorXf::Zero(num_parameters);
  v_ = Eigen::VectorXf::Zero(num_parameters);
}

void Adam::Step(Eigen::Ref<Eigen::VectorXf> parameters, const Eigen::Ref<const Eigen::VectorXf>& gradient) {
  if (parameters.size() != m_.size() || gradient.size() != m_.size()) {
    throw std::invalid_argument("Adam::Step: parameters and gradient must have " + std::to_string(m_.size()) +
                                " entries (got " + std::to_string(parameters.size()) + " and " +
                                std::to_string(gradient.size()) + ")");
  }
  ++step_count_;
  const internal::ScopedFlushDenormals flush_denormals;
  const double t = static_cast<double>(step_count_);
  // 1 - beta is formed in double, as PyTorch does: 1.0f - 0.999f loses five digits.
  const auto beta1 = static_cast<float>(options_.beta1);
  const auto beta2 = static_cast<float>(options_.beta2);
  const auto one_minus_beta1 = static_cast<float>(1.0 - options_.beta1);
  const auto one_minus_beta2 = static_cast<float>(1.0 - options_.beta2);
  const auto step_size = static_cast<float>(options_.learning_rate / (1.0 - std::pow(options_.beta1, t)));
  const auto sqrt_correction2 = static_cast<float>(std::sqrt(1.0 - std::pow(options_.beta2, t)));
  const auto epsilon = static_cast<float>(options_.epsilon);
  m_ = beta1 * m_ + one_minus_beta1 * gradient;
  v_ = beta2 * v_ + one_minus_beta2 * gradient.cwiseAbs2();
  parameters.array() -= step_size * (m_.array() / (v_.array().sqrt() / sqrt_correction2 + epsilon));
}

void Adam::set_learning_rate(double learning_rate) {
  if (!(learning_rate > 0.0) || !std::isfinite(learning_rate)) {
    throw std::invalid_argument("Adam::set_learning_rate: expected a finite learning rate > 0, got " +
                                std::to_string(learning_rate));
  }
  options_.learning_rate = learning_rate;
}

void Adam::SetState(const Eigen::VectorXf& first_moment, const Eigen::VectorXf& second_moment, int64_t step_count) {
  if (first_moment.size() != m_.size() || second_moment.size() != v_.size() || step_count < 0) {
    throw std::invalid_argument("Adam::SetState: expected two moments of size " + std::to_string(m_.size()) +
                                " and a non-negative step count (got sizes " + std::to_string(first_moment.size()) +
                                " and " + std::to_string(second_moment.size()) + ", step count " +
                                std::to_string(step_count) + ")");
  }
  m_ = first_moment;
  v_ = second_moment;
  step_count_ = step_count;
}

void Adam::WriteTo(BinaryWriter* writer) const {
  writer->WriteF64(options_.learning_rate);
  writer->WriteF64(options_.beta1);
  writer->WriteF64(options_.beta2);
  writer->WriteF64(options_.epsilon);
  writer->WriteI64(step_count_);
  writer->WriteFloats(m_.data(), m_.size());
  writer->WriteFloats(v_.data(), v_.size());
}

void Adam::ReadFrom(BinaryReader* reader, const std::string& what) {
  const double values[4] = {reader->ReadF64("Adam learning rate"), reader->ReadF64("Adam beta1"),
                            reader->ReadF64("Adam beta2"), reader->ReadF64("Adam epsilon")};
  const double expected[4] = {options_.learning_rate, options_.beta1, options_.beta2, options_.epsilon};
  const char* names[4] = {"learning rate", "beta1", "beta2", "epsilon"};
  for (int i = 0; i < 4; ++i) {
    if (values[i] != expected[i]) {
      reader->Fail(what + " " + names[i] + " differs (expected " + std::to_string(expected[i]) + ", got " +
                   std::to_string(values[i]) + ")");
    }
  }
  const int64_t step_count = reader->ReadI64("Adam step count");
  if (step_count < 0) reader->Fail("corrupt payload: " + what + " step count is negative");
  reader->ReadFloats((what + " first moment").c_str(), m_.data(), m_.size());
  reader->ReadFloats((what + " second moment").c_str(), v_.data(), v_.size());
  step_count_ = step_count;
}

}  // namespace rcdpr::learning
