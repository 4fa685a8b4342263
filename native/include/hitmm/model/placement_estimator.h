// Where the second person starts: the tokenizer is shared by both persons and root-relative, so
// the tokens carry each person's motion but not the offset between the two at frame 0. This
// estimator predicts it from the text and the decoded motion, in one of two forms (the config's
// `inputs`):
//   "first_frame": cond [B, Dt], first [B, 2, 262] (normalised root-relative frame 0 of person 1,
//     person 2) -> concat [B, Dt + 524] -> fc1 -> LayerNorm -> GELU -> dropout -> fc2 -> GELU -> out
//     -> offset [B, 2].
//   "path": K = placement_path_samples times spread over the whole motion. At each time t_k the
//     same MLP reads the text and both persons' root-relative joints and says where person 2's
//     pelvis is from person 1's then (r_k [2]) and how sure it is (a logit a_k). Each persons'
//     displacement since frame 0, d_i(t_k) (its integrated pelvis velocity), turns r_k into a
//     frame-0 offset; the offsets are averaged by softmax(a) over time:
//       x_k = [cond, joints1(t_k), joints2(t_k), t_k / (F - 1)]  [B, K, Dt + 133]
//       -> fc1 -> LayerNorm -> GELU -> dropout -> fc2 -> GELU -> out -> (a_k, r_k)  [B, K, 3]
//       offset = sum_k softmax(a)_k (r_k + d1(t_k) - d2(t_k))                    [B, 2]
//     Frame 0 alone cannot say where a person who walks up to the other starts (contact kinds
//     start 1.4-1.6 m apart and close to a few centimetres), the time they meet can.
// offset: person 2's frame-0 pelvis X/Z minus person 1's, metres, in the shared frame. Trained with
// an L1 loss in the `length` stage, beside the length estimator.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <string>

#include "hitmm/motion/normalizer.h"

namespace hitmm {

constexpr int64_t placement_path_samples = 32;  // K
constexpr int64_t placement_path_dims = 68;     // 22 x 3 root-relative joints (metres) + d [2]

struct PlacementConfig {
  std::string name = "default";
  int64_t cond_dim = 128;  // text condition Dt
  int64_t hidden = 256;
  double dropout = 0.1;
  std::string inputs = "first_frame";  // or "path"; configs from before the path have no field

  bool reads_path() const { return inputs == "path"; }
  void validate() const;
  std::string to_json() const;
  static PlacementConfig from_json(const std::string& text, const std::string& source_name);
};

// What the estimator reads of a decoded pair.
struct PlacementInput {
  at::Tensor first;  // [B, 2, 262] normalised root-relative frame 0
  at::Tensor path;   // [B, 2, K, 68] per person, at K times spread over its frames: joints, d
};
// local: normalised root-relative features [B, 2, F, 262] (the tokenizer's form); frames [B] int64:
// each row's motion frames (<= F; the rest is padding and not read).
PlacementInput placement_input(const Normalizer& normalizer, const at::Tensor& local, const at::Tensor& frames);

class PlacementEstimatorImpl : public torch::nn::Module {
 public:
  explicit PlacementEstimatorImpl(const PlacementConfig& config);

  torch::Tensor forward(const torch::Tensor& cond, const PlacementInput& input);  // -> [B, 2]
  // Mean L1 (metres) against offset [B, 2].
  torch::Tensor loss(const torch::Tensor& cond, const PlacementInput& input, const torch::Tensor& offset);

  void set_dropout_seed(uint64_t seed);
  const PlacementConfig& config() const { return config_; }

  torch::nn::Linear fc1{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear fc2{nullptr};
  torch::nn::Linear out{nullptr};

 private:
  torch::Tensor mlp(const torch::Tensor& x);  // [..., in] -> [..., out]
  torch::Tensor from_first_frame(const torch::Tensor& cond, const torch::Tensor& first);
  torch::Tensor from_path(const torch::Tensor& cond, const torch::Tensor& path);

  PlacementConfig config_;
  at::Generator dropout_generator_;
};
TORCH_MODULE(PlacementEstimator);

}  // namespace hitmm
