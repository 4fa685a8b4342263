// Text-to-length estimator: cond [B, Dt] -> a distribution over token-length bins, so that a
// caller need not give the target length.
//
// Bins are per-person token lengths: bin i <-> n_b = min_tokens + i, i in [0, n_bins); with the
// tokenizer's x4 downsampling one bin is 4 frames and the defaults 3..75 tokens cover the
// dataset's 15..300 frames. MLP: fc1 -> LayerNorm -> GELU -> dropout -> fc2 -> GELU -> out.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <string>

namespace hitmm {

struct LengthEstimatorConfig {
  std::string name = "default";
  int64_t cond_dim = 128;  // text condition Dt (the built-in text encoder's width)
  int64_t hidden = 256;
  double dropout = 0.1;
  int64_t min_tokens = 3;   // 15 frames / 4
  int64_t max_tokens = 75;  // 300 frames / 4

  int64_t n_bins() const { return max_tokens - min_tokens + 1; }
  void validate() const;
  std::string to_json() const;
  static LengthEstimatorConfig from_json(const std::string& text, const std::string& source_name);
  static LengthEstimatorConfig default_config() { return LengthEstimatorConfig{}; }
};

class LengthEstimatorImpl : public torch::nn::Module {
 public:
  explicit LengthEstimatorImpl(const LengthEstimatorConfig& config);

  torch::Tensor forward(const torch::Tensor& cond);  // [B, Dt] -> logits [B, n_bins]
  // Mean CE against lengths [B] int64 (token lengths; values outside [min_tokens, max_tokens]
  // count as the nearest bin).
  torch::Tensor loss(const torch::Tensor& cond, const torch::Tensor& lengths);
  torch::Tensor length_to_bin(const torch::Tensor& lengths) const;  // [B] -> [B] bins (clamped)
  torch::Tensor bin_to_length(const torch::Tensor& bins) const;     // [B] -> [B] token lengths
  // The most likely length [B] int64 (no gradient).
  torch::Tensor argmax_lengths(const torch::Tensor& cond);
  // A length drawn from softmax(logits / temperature) [B] int64; temperature > 0.
  torch::Tensor sample_lengths(const torch::Tensor& cond, const at::Generator& generator, double temperature = 1.0);

  void set_dropout_seed(uint64_t seed);
  const LengthEstimatorConfig& config() const { return config_; }

  torch::nn::Linear fc1{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear fc2{nullptr};
  torch::nn::Linear out{nullptr};

 private:
  LengthEstimatorConfig config_;
  at::Generator dropout_generator_;
};
TORCH_MODULE(LengthEstimator);

}  // namespace hitmm
