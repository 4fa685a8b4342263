// Where the second person starts: the tokenizer is shared by both persons and root-relative, so
// the tokens carry each person's motion but not the offset between the two at frame 0. This MLP
// predicts it from the text and both persons' first decoded frame (which holds their heights,
// postures and facings):
//   cond [B, Dt], first [B, 2, 262] (normalised root-relative frame 0 of person 1, person 2)
//     -> concat [B, Dt + 524] -> fc1 -> LayerNorm -> GELU -> dropout -> fc2 -> GELU -> out
//     -> offset [B, 2]: person 2's frame-0 pelvis X/Z minus person 1's, metres, in the shared frame.
// Trained with an L1 loss in the `length` stage, beside the length estimator.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <string>

namespace hitmm {

struct PlacementConfig {
  std::string name = "default";
  int64_t cond_dim = 128;  // text condition Dt
  int64_t hidden = 256;
  double dropout = 0.1;

  void validate() const;
  std::string to_json() const;
  static PlacementConfig from_json(const std::string& text, const std::string& source_name);
};

class PlacementEstimatorImpl : public torch::nn::Module {
 public:
  explicit PlacementEstimatorImpl(const PlacementConfig& config);

  torch::Tensor forward(const torch::Tensor& cond, const torch::Tensor& first);  // -> [B, 2]
  // Mean L1 (metres) against offset [B, 2].
  torch::Tensor loss(const torch::Tensor& cond, const torch::Tensor& first, const torch::Tensor& offset);

  void set_dropout_seed(uint64_t seed);
  const PlacementConfig& config() const { return config_; }

  torch::nn::Linear fc1{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear fc2{nullptr};
  torch::nn::Linear out{nullptr};

 private:
  PlacementConfig config_;
  at::Generator dropout_generator_;
};
TORCH_MODULE(PlacementEstimator);

}  // namespace hitmm
