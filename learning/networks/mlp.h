#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"

namespace rcdpr::learning {

// Element-wise nonlinearity applied after a dense layer's affine map.
enum class Activation { kIdentity, kRelu, kTanh };

// "identity", "relu" or "tanh".
std::string ActivationName(Activation activation);
// Inverse of ActivationName; throws std::invalid_argument for any other name, listing the valid ones.
Activation ParseActivation(const std::string& name);

// A multilayer perceptron in float32 on Eigen: dense layers y_l = act_l(W_l y_(l-1) + b_l), the
// building block of the six TD3 networks (actor, two critics, three targets; Fujimoto et al. 2018).
//
// Batches are column-major matrices with one sample per column. All parameters live in one flat
// vector, layer by layer, each layer as W_l (column-major, out x in) followed by b_l, the order of
// a PyTorch state_dict, so that Adam, Polyak averaging and checkpoints work on one array.
// Run-time buffers live in a Workspace sized for one batch size, so a const Mlp can be evaluated
// at several batch sizes (training batch, single-sample inference) and on several threads (one
// Workspace each); Forward and Backward allocate no memory. Layers whose output width is a multiple
// of the SIMD width (8 with AVX) run on a register-tiled kernel with fused bias and ReLU
// (dense_kernel.h), the others on Eigen's products; both are checked against finite differences.
//
// Initialisation is PyTorch's default for nn.Linear, as in the TD3 reference implementation:
// weights and biases uniform on [-1/sqrt(fan_in), 1/sqrt(fan_in)], drawn from `seed`.
class Mlp {
 public:
  // What Backward computes.
  enum class Gradients { kParameters, kInput, kParametersAndInput };

  // Buffers for the forward and backward passes of one Mlp shape at one batch size.
  class Workspace {
   public:
    Workspace(const Mlp& mlp, int batch_size);

    int batch_size() const { return batch_size_; }
    // d(loss)/d(input) from the last Backward that asked for it (input_size x batch_size).
    const Eigen::MatrixXf& input_gradient() const { return input_gradient_; }

   private:
    friend class Mlp;

    int batch_size_;
    bool has_forward_ = false;
    // activations_[0] is a copy of the input; activations_[l] the output of layer l.
    std::vector<Eigen::MatrixXf> activations_;
    // deltas_[l]: d(loss)/d(pre-activation of layer l + 1).
    std::vector<Eigen::MatrixXf> deltas_;
    Eigen::MatrixXf input_gradient_;
    // transposed_weights_[l]: scratch copy of W_l^T for back-propagation.
    std::vector<Eigen::MatrixXf> transposed_weights_;
  };

  // layer_sizes = {input, hidden..., output} (at least two entries, all positive); one activation
  // per layer (layer_sizes.size() - 1 of them).
  Mlp(std::vector<int> layer_sizes, std::vector<Activation> activations, uint64_t seed);

  int input_size() const { return layer_sizes_.front(); }
  int output_size() const { return layer_sizes_.back(); }
  int num_layers() const { return static_cast<int>(activations_.size()); }
  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  const std::vector<int>& layer_sizes() const { return layer_sizes_; }
  const std::vector<Activation>& activations() const { return activations_; }
  // "[3, 64, 64, 1] relu-relu-tanh", for messages.
  std::string DescribeShape() const;

  const Eigen::VectorXf& parameters() const { return parameters_; }
  // Setting these changes the network; the size must stay num_parameters().
  Eigen::VectorXf& mutable_parameters() { return parameters_; }
  // d(loss)/d(parameters) from the last Backward that computed it, in the layout of parameters().
  const Eigen::VectorXf& gradient() const { return gradient_; }

  Eigen::Map<const Eigen::MatrixXf> weight(int layer) const;
  Eigen::Map<const Eigen::VectorXf> bias(int layer) const;

  // Redraws every parameter from the PyTorch default distribution with `seed`.
  void Initialize(uint64_t seed);

  // Evaluates the network on `input` (input_size x batch, batch = workspace->batch_size()) and
  // returns the output (output_size x batch), which stays valid in the workspace until its next use.
  const Eigen::MatrixXf& Forward(const Eigen::Ref<const Eigen::MatrixXf>& input, Workspace* workspace) const;

  // Back-propagates d(loss)/d(output) (output_size x batch) through the last Forward done with
  // `workspace`. Overwrites gradient() (not accumulated) and/or workspace->input_gradient().
  void Backward(const Eigen::Ref<const Eigen::MatrixXf>& output_gradient, Workspace* workspace,
                Gradients gradients = Gradients::kParameters);

  // Writes the shape (layer sizes, activations) and the parameters.
  void WriteTo(BinaryWriter* writer) const;
  // A network written by WriteTo; `what` names it in error messages.
  static Mlp ReadFrom(BinaryReader* reader, const std::string& what);
  // Reads a network written by WriteTo into this one; fails with "wrong shape" (naming `what`)
  // unless the stored layer sizes and activations equal this network's.
  void ReadParametersFrom(BinaryReader* reader, const std::string& what);

 private:
  void CheckLayer(const char* caller, int layer) const;
  void CheckWorkspace(const char* caller, const Workspace& workspace) const;

  std::vector<int> layer_sizes_;
  std::vector<Activation> activations_;
  std::vector<int> weight_offsets_;
  std::vector<int> bias_offsets_;
  Eigen::VectorXf parameters_;
  Eigen::VectorXf gradient_;
};

}  // namespace rcdpr::learning
