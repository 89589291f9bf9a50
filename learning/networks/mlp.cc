#include "learning/networks/mlp.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "learning/common/random_generator.h"
#include "learning/networks/dense_kernel.h"

namespace rcdpr::learning {
namespace {

std::string JoinSizes(const std::vector<int>& sizes) {
  std::string text = "[";
  for (size_t i = 0; i < sizes.size(); ++i) text += (i == 0 ? "" : ", ") + std::to_string(sizes[i]);
  return text + "]";
}

// Multiplies `delta` (d loss / d output of a layer) in place by the derivative of the layer's
// activation, written in terms of the activation's output `y`: relu' = [y > 0], tanh' = 1 - y^2.
void ApplyActivationDerivative(Activation activation, const Eigen::MatrixXf& y, Eigen::MatrixXf* delta) {
  switch (activation) {
    case Activation::kIdentity: return;
    case Activation::kRelu: *delta = (y.array() > 0.0f).select(delta->array(), 0.0f); return;
    case Activation::kTanh: delta->array() *= 1.0f - y.array().square(); return;
  }
}

// delta_in = W^T delta_out. A single-output layer (the critics' last) makes this an outer
// product, which Eigen runs as a rank-1 GEMM; scaling W^T column by column is ~3x faster there.
void PropagateDelta(const Eigen::Map<const Eigen::MatrixXf>& w, const Eigen::MatrixXf& delta_out,
                    Eigen::MatrixXf* delta_in) {
  if (w.rows() == 1) {
    for (Eigen::Index j = 0; j < delta_out.cols(); ++j) delta_in->col(j) = delta_out(0, j) * w.row(0).transpose();
  } else {
    delta_in->noalias() = w.transpose() * delta_out;
  }
}

}  // namespace

std::string ActivationName(Activation activation) {
  switch (activation) {
    case Activation::kIdentity: return "identity";
    case Activation::kRelu: return "relu";
    case Activation::kTanh: return "tanh";
  }
  throw std::invalid_argument("ActivationName: unknown activation value " +
                              std::to_string(static_cast<int>(activation)));
}

Activation ParseActivation(const std::string& name) {
  if (name == "identity") return Activation::kIdentity;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  throw std::invalid_argument("ParseActivation: unknown activation '" + name +
                              "' (expected one of identity, relu, tanh)");
}

Mlp::Workspace::Workspace(const Mlp& mlp, int batch_size) : batch_size_(batch_size) {
  if (batch_size <= 0) {
    throw std::invalid_argument("Mlp::Workspace: batch size must be positive (got " + std::to_string(batch_size) + ")");
  }
  for (int size : mlp.layer_sizes_) activations_.emplace_back(Eigen::MatrixXf::Zero(size, batch_size));
  for (int l = 0; l < mlp.num_layers(); ++l) {
    deltas_.emplace_back(Eigen::MatrixXf::Zero(mlp.layer_sizes_[l + 1], batch_size));
  }
  input_gradient_ = Eigen::MatrixXf::Zero(mlp.input_size(), batch_size);
  for (int l = 0; l < mlp.num_layers(); ++l) {
    transposed_weights_.emplace_back(Eigen::MatrixXf::Zero(mlp.layer_sizes_[l], mlp.layer_sizes_[l + 1]));
  }
}

Mlp::Mlp(std::vector<int> layer_sizes, std::vector<Activation> activations, uint64_t seed)
    : layer_sizes_(std::move(layer_sizes)), activations_(std::move(activations)) {
  if (layer_sizes_.size() < 2) {
    throw std::invalid_argument("Mlp::Mlp: need at least an input and an output size (got layer sizes " +
                                JoinSizes(layer_sizes_) + ")");
  }
  for (int size : layer_sizes_) {
    if (size <= 0) {
      throw std::invalid_argument("Mlp::Mlp: layer sizes must be positive (got " + JoinSizes(layer_sizes_) + ")");
    }
  }
  if (activations_.size() != layer_sizes_.size() - 1) {
    throw std::invalid_argument("Mlp::Mlp: need one activation per layer (expected " +
                                std::to_string(layer_sizes_.size() - 1) + ", got " +
                                std::to_string(activations_.size()) + ")");
  }
  int offset = 0;
  for (int l = 0; l < num_layers(); ++l) {
    weight_offsets_.push_back(offset);
    offset += layer_sizes_[l + 1] * layer_sizes_[l];
    bias_offsets_.push_back(offset);
    offset += layer_sizes_[l + 1];
  }
  parameters_ = Eigen::VectorXf::Zero(offset);
  gradient_ = Eigen::VectorXf::Zero(offset);
  Initialize(seed);
}

std::string Mlp::DescribeShape() const {
  std::string text = JoinSizes(layer_sizes_) + " ";
  for (size_t l = 0; l < activations_.size(); ++l) text += (l == 0 ? "" : "-") + ActivationName(activations_[l]);
  return text;
}

Eigen::Map<const Eigen::MatrixXf> Mlp::weight(int layer) const {
  CheckLayer("Mlp::weight", layer);
  return {parameters_.data() + weight_offsets_[layer], layer_sizes_[layer + 1], layer_sizes_[layer]};
}

Eigen::Map<const Eigen::VectorXf> Mlp::bias(int layer) const {
  CheckLayer("Mlp::bias", layer);
  return {parameters_.data() + bias_offsets_[layer], layer_sizes_[layer + 1]};
}

void Mlp::Initialize(uint64_t seed) {
  RandomGenerator generator(seed);
  for (int l = 0; l < num_layers(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(layer_sizes_[l]));
    const int count = layer_sizes_[l + 1] * (layer_sizes_[l] + 1);
    for (int i = 0; i < count; ++i) {
      parameters_[weight_offsets_[l] + i] = static_cast<float>(generator.Uniform(-bound, bound));
    }
  }
}

const Eigen::MatrixXf& Mlp::Forward(const Eigen::Ref<const Eigen::MatrixXf>& input, Workspace* workspace) const {
  CheckWorkspace("Mlp::Forward", *workspace);
  if (input.rows() != input_size() || input.cols() != workspace->batch_size_) {
    throw std::invalid_argument("Mlp::Forward: input has size " + std::to_string(input.rows()) + "x" +
                                std::to_string(input.cols()) + " (expected " + std::to_string(input_size()) + "x" +
                                std::to_string(workspace->batch_size_) + ")");
  }
  std::vector<Eigen::MatrixXf>& y = workspace->activations_;
  y[0] = input;
  for (int l = 0; l < num_layers(); ++l) {
    const Eigen::Map<const Eigen::MatrixXf> w(parameters_.data() + weight_offsets_[l], layer_sizes_[l + 1],
                                              layer_sizes_[l]);
    const Eigen::Map<const Eigen::VectorXf> b(parameters_.data() + bias_offsets_[l], layer_sizes_[l + 1]);
    Eigen::MatrixXf& out = y[l + 1];
    if (internal::DenseKernelApplies(out.rows())) {
      const internal::DenseEpilogue epilogue =
          activations_[l] == Activation::kRelu ? internal::DenseEpilogue::kBiasRelu : internal::DenseEpilogue::kBias;
      internal::DenseMultiply(w.data(), w.rows(), y[l].data(), 1, y[l].rows(), out.rows(), out.cols(), w.cols(),
                              epilogue, b.data(), 0, out.data(), out.rows());
      if (activations_[l] == Activation::kTanh) out = out.array().tanh().matrix();
      continue;
    }
    out.noalias() = w * y[l];
    // Bias and activation in one pass over the product.
    switch (activations_[l]) {
      case Activation::kIdentity: out.colwise() += b; break;
      case Activation::kRelu: out = (out.colwise() + b).cwiseMax(0.0f); break;
      case Activation::kTanh: out = (out.colwise() + b).array().tanh().matrix(); break;
    }
  }
  workspace->has_forward_ = true;
  return y.back();
}

void Mlp::Backward(const Eigen::Ref<const Eigen::MatrixXf>& output_gradient, Workspace* workspace,
                   Gradients gradients) {
  CheckWorkspace("Mlp::Backward", *workspace);
  if (!workspace->has_forward_) {
    throw std::logic_error("Mlp::Backward: the workspace holds no forward pass (call Forward first)");
  }
  if (output_gradient.rows() != output_size() || output_gradient.cols() != workspace->batch_size_) {
    throw std::invalid_argument("Mlp::Backward: output gradient has size " + std::to_string(output_gradient.rows()) +
                                "x" + std::to_string(output_gradient.cols()) + " (expected " +
                                std::to_string(output_size()) + "x" + std::to_string(workspace->batch_size_) + ")");
  }
  const bool parameter_gradient = gradients != Gradients::kInput;
  const bool input_gradient = gradients != Gradients::kParameters;
  const std::vector<Eigen::MatrixXf>& y = workspace->activations_;
  std::vector<Eigen::MatrixXf>& delta = workspace->deltas_;
  const int last = num_layers() - 1;
  delta[last] = output_gradient;
  ApplyActivationDerivative(activations_[last], y[last + 1], &delta[last]);
  for (int l = last; l >= 0; --l) {
    const int rows = layer_sizes_[l + 1];
    const int cols = layer_sizes_[l];
    if (parameter_gradient) {
      Eigen::Map<Eigen::MatrixXf> dw(gradient_.data() + weight_offsets_[l], rows, cols);
      Eigen::Map<Eigen::VectorXf> db(gradient_.data() + bias_offsets_[l], rows);
      if (internal::DenseKernelApplies(rows)) {
        // dw(i, c) = sum_b delta(i, b) y(c, b): B = y^T, read with row stride y.rows().
        internal::DenseMultiply(delta[l].data(), rows, y[l].data(), y[l].rows(), 1, rows, cols, delta[l].cols(),
                                internal::DenseEpilogue::kNone, nullptr, 0, dw.data(), rows);
      } else {
        dw.noalias() = delta[l] * y[l].transpose();
      }
      db.noalias() = delta[l].rowwise().sum();
    }
    const Eigen::Map<const Eigen::MatrixXf> w(parameters_.data() + weight_offsets_[l], rows, cols);
    if (l > 0 && rows > 1 && internal::DenseKernelApplies(cols)) {
      // delta[l - 1] = (W^T delta[l]) .* act'(y[l]), through the kernel on a transposed copy of W
      // (a 64x64 transpose is cheaper than the operand packing of Eigen's transposed product).
      Eigen::MatrixXf& transposed = workspace->transposed_weights_[l];
      internal::Transpose(w, &transposed);
      const bool relu = activations_[l - 1] == Activation::kRelu;
      internal::DenseMultiply(transposed.data(), cols, delta[l].data(), 1, rows, cols, delta[l].cols(), rows,
                              relu ? internal::DenseEpilogue::kReluMask : internal::DenseEpilogue::kNone,
                              relu ? y[l].data() : nullptr, cols, delta[l - 1].data(), cols);
      if (!relu) ApplyActivationDerivative(activations_[l - 1], y[l], &delta[l - 1]);
    } else if (l > 0) {
      PropagateDelta(w, delta[l], &delta[l - 1]);
      ApplyActivationDerivative(activations_[l - 1], y[l], &delta[l - 1]);
    } else if (input_gradient) {
      PropagateDelta(w, delta[0], &workspace->input_gradient_);
    }
  }
}

void Mlp::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(layer_sizes_.size());
  for (int size : layer_sizes_) writer->WriteU64(static_cast<uint64_t>(size));
  for (Activation activation : activations_) writer->WriteString(ActivationName(activation));
  writer->WriteFloats(parameters_.data(), parameters_.size());
}

Mlp Mlp::ReadFrom(BinaryReader* reader, const std::string& what) {
  // Bounds that no network of this project comes near; they keep a damaged size from turning into a
  // huge allocation before the parameter count check can reject it.
  constexpr uint64_t kMaxLayers = 64;
  constexpr uint64_t kMaxLayerSize = 1 << 20;
  const uint64_t count = reader->ReadU64("layer count");
  if (count < 2 || count > kMaxLayers) {
    reader->Fail("corrupt payload: " + what + " has " + std::to_string(count) + " layer sizes (expected 2 to " +
                 std::to_string(kMaxLayers) + ")");
  }
  std::vector<int> sizes;
  for (uint64_t i = 0; i < count; ++i) {
    const uint64_t size = reader->ReadU64("layer size");
    if (size == 0 || size > kMaxLayerSize) {
      reader->Fail("corrupt payload: " + what + " layer size " + std::to_string(size) + " (expected 1 to " +
                   std::to_string(kMaxLayerSize) + ")");
    }
    sizes.push_back(static_cast<int>(size));
  }
  std::vector<Activation> activations;
  for (uint64_t i = 0; i + 1 < count; ++i) {
    const std::string name = reader->ReadString("activation");
    try {
      activations.push_back(ParseActivation(name));
    } catch (const std::invalid_argument&) {
      reader->Fail("corrupt payload: " + what + " has unknown activation '" + name + "'");
    }
  }
  // The parameter count (at most 63 * 2^40 + 2^20 here: no overflow) must fit what is left of the
  // file, and an int, before the network is allocated.
  uint64_t num_parameters = 0;
  for (size_t l = 0; l + 1 < sizes.size(); ++l) {
    num_parameters += static_cast<uint64_t>(sizes[l]) * static_cast<uint64_t>(sizes[l + 1]) + sizes[l + 1];
  }
  reader->ExpectAvailable((what + " parameters").c_str(), num_parameters, sizeof(float));
  if (num_parameters > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
    reader->Fail("corrupt payload: " + what + " has " + std::to_string(num_parameters) + " parameters (at most " +
                 std::to_string(std::numeric_limits<int>::max()) + ")");
  }
  Mlp mlp(std::move(sizes), std::move(activations), 0);
  reader->ReadFloats((what + " parameters").c_str(), mlp.parameters_.data(), mlp.parameters_.size());
  return mlp;
}

void Mlp::ReadParametersFrom(BinaryReader* reader, const std::string& what) {
  Mlp stored = ReadFrom(reader, what);
  if (stored.layer_sizes_ != layer_sizes_ || stored.activations_ != activations_) {
    reader->Fail("wrong shape: " + what + " is " + stored.DescribeShape() + " (expected " + DescribeShape() + ")");
  }
  parameters_ = stored.parameters_;
}

void Mlp::CheckLayer(const char* caller, int layer) const {
  if (layer < 0 || layer >= num_layers()) {
    throw std::out_of_range(std::string(caller) + ": layer index " + std::to_string(layer) +
                            " out of range (expected 0 to " + std::to_string(num_layers() - 1) + ")");
  }
}

void Mlp::CheckWorkspace(const char* caller, const Workspace& workspace) const {
  bool matches = workspace.activations_.size() == layer_sizes_.size();
  for (size_t i = 0; matches && i < layer_sizes_.size(); ++i) {
    matches = workspace.activations_[i].rows() == layer_sizes_[i];
  }
  if (!matches) {
    std::vector<int> sizes;
    for (const Eigen::MatrixXf& y : workspace.activations_) sizes.push_back(static_cast<int>(y.rows()));
    throw std::invalid_argument(std::string(caller) + ": workspace was made for layer sizes " + JoinSizes(sizes) +
                                " (expected " + JoinSizes(layer_sizes_) + ")");
  }
}

}  // namespace rcdpr::learning
