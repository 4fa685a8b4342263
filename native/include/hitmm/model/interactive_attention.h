// Interactive attention: the two persons' streams of an interleaved sequence attend to
// themselves and to each other, with the SAME weights for both persons.
//
//   x [B, 2n, D] -> split by parity: s1 = x[:, 0::2], s2 = x[:, 1::2]   [B, n, D] each
//   batched as s = [s1; s2] [2B, n, D], other = [s2; s1]
//   s = s + drop(self_attn(norm_self(s)))                      (within each stream)
//   s = s + drop(cross_attn(norm_cross(s), norm_cross(other)))  (s1 <- s2 and s2 <- s1)
//   s = s + drop(ffn(norm_ff(s)))
//   -> re-interleave [B, 2n, D]
// Every norm is an AdaLayerNorm on the text condition c [B, C]. stream_valid [B, n] marks the
// real time steps (t < n_b), which are the same for both persons.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include "hitmm/model/adaln_block.h"

namespace hitmm {

class InteractiveAttentionImpl : public torch::nn::Module {
 public:
  InteractiveAttentionImpl(int64_t dim, int64_t n_heads, int64_t ff_dim, int64_t cond_dim, double dropout,
                           at::Generator dropout_generator);
  // x [B, 2n, D], c [B, C], stream_valid [B, n] bool -> [B, 2n, D]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& c, const torch::Tensor& stream_valid);

  AdaLayerNorm norm_self{nullptr}, norm_cross{nullptr}, norm_ff{nullptr};
  MultiHeadAttention self_attn{nullptr}, cross_attn{nullptr};
  FeedForward ffn{nullptr};

 private:
  double dropout_;
  at::Generator generator_;
};
TORCH_MODULE(InteractiveAttention);

}  // namespace hitmm
