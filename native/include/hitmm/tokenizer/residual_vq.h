// Residual vector quantizer: Q = n_layers Quantizer layers, each quantizing what the layers
// before it left over.
//
//   residual = x; out = 0
//   for layer q in 0..n_active-1:  c_q = layer_q(residual); out += c_q; residual -= c_q
//   quantized = x + sg(out - x)                        (straight-through gradient to x)
//   commitment = mean over active layers of MSE(residual_q, sg(c_q))
//
// Quantize dropout (training only): with probability quantize_dropout_prob per call, only layers
// 0..k are run, k ~ U{0, ..., Q-1}; layer 0 is always run. Index -1 marks a layer that was not run
// (or a position with no token) and dequantizes as a zero contribution.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <vector>

#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

struct ResidualVqOutput {
  torch::Tensor quantized;   // [N, code_dim] straight-through
  torch::Tensor indices;     // [N, Q] int64, -1 in the layers not run
  torch::Tensor commitment;  // scalar
  int64_t n_active_layers = 0;
};

class ResidualVqImpl : public torch::nn::Module {
 public:
  explicit ResidualVqImpl(const QuantizerConfig& config);

  // x [N, code_dim]. n_active_layers in [1, Q] forces that many layers; 0 means all layers, or
  // quantize dropout when training.
  ResidualVqOutput forward(const torch::Tensor& x, const at::Generator& generator,
                           int64_t n_active_layers = 0);

  // Nearest codes in every layer, no codebook update: [N, code_dim] -> [N, Q] int64.
  torch::Tensor quantize(const torch::Tensor& x) const;
  // indices [..., Q'] with Q' <= Q (missing layers count as absent), -1 = absent
  // -> sum of the codes [..., code_dim].
  torch::Tensor dequantize(const torch::Tensor& indices) const;

  int64_t n_layers() const { return config_.n_layers; }
  int64_t n_codes() const { return config_.n_codes; }
  int64_t code_dim() const { return config_.code_dim; }
  Quantizer layer(int64_t q) const { return quantizers_.at(static_cast<size_t>(q)); }

  torch::nn::ModuleList layers;  // of Quantizer

 private:
  int64_t sample_active_layers(const at::Generator& generator) const;

  QuantizerConfig config_;
  std::vector<Quantizer> quantizers_;
};
TORCH_MODULE(ResidualVq);

// Evaluation helpers over tokens [..., Q] int64 (-1 entries are ignored):
// code_usage -> [Q, n_codes] int64 counts; code_perplexity -> [Q] float64,
// exp(entropy of the layer's code histogram), 0 for a layer with no tokens.
torch::Tensor code_usage(const torch::Tensor& indices, int64_t n_codes);
torch::Tensor code_perplexity(const torch::Tensor& indices, int64_t n_codes);

}  // namespace hitmm
