// Building blocks shared by the TMT and the TRT.
//
//   AdaLayerNorm:        x [B, L, D], c [B, C] -> LayerNorm(x) * (1 + scale(c)) + shift(c)
//                        (no affine of its own; "modulation" = Linear(C, 2D), zero-initialised,
//                        so every block starts as a plain LayerNorm)
//   MultiHeadAttention:  query [B, Lq, D], context [B, Lk, D], key_valid [B, Lk] bool -> [B, Lq, D]
//                        (keys where key_valid is false get zero weight; every query row needs
//                        at least one valid key)
//   FeedForward:         [B, L, D] -> Linear(D, ff) -> GELU -> dropout -> Linear(ff, D)
//   AdaLnBlock:          x = x + drop(attn(norm1(x, c)));  x = x + drop(ffn(norm2(x, c)))
//
// Dropout draws from the generator handed in at construction (a shared handle: the owning model
// reseeds it), and only in training mode.
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

namespace hitmm {

class AdaLayerNormImpl : public torch::nn::Module {
 public:
  AdaLayerNormImpl(int64_t dim, int64_t cond_dim);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& c);  // [B, L, D], [B, C]

  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear modulation{nullptr};  // [C] -> [2D]: scale, shift
};
TORCH_MODULE(AdaLayerNorm);

class MultiHeadAttentionImpl : public torch::nn::Module {
 public:
  MultiHeadAttentionImpl(int64_t dim, int64_t n_heads, double dropout, at::Generator dropout_generator);
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& context,
                        const torch::Tensor& key_valid);

  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, out_proj{nullptr};

 private:
  int64_t dim_;
  int64_t n_heads_;
  double dropout_;
  at::Generator generator_;
};
TORCH_MODULE(MultiHeadAttention);

class FeedForwardImpl : public torch::nn::Module {
 public:
  FeedForwardImpl(int64_t dim, int64_t ff_dim, double dropout, at::Generator dropout_generator);
  torch::Tensor forward(const torch::Tensor& x);

  torch::nn::Linear fc1{nullptr}, fc2{nullptr};

 private:
  double dropout_;
  at::Generator generator_;
};
TORCH_MODULE(FeedForward);

// AdaLN-conditioned self-attention + FFN over one sequence.
class AdaLnBlockImpl : public torch::nn::Module {
 public:
  AdaLnBlockImpl(int64_t dim, int64_t n_heads, int64_t ff_dim, int64_t cond_dim, double dropout,
                 at::Generator dropout_generator);
  // x [B, L, D], c [B, C], key_valid [B, L] bool -> [B, L, D]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& c, const torch::Tensor& key_valid);

  AdaLayerNorm norm1{nullptr}, norm2{nullptr};
  MultiHeadAttention attn{nullptr};
  FeedForward ffn{nullptr};

 private:
  double dropout_;
  at::Generator generator_;
};
TORCH_MODULE(AdaLnBlock);

}  // namespace hitmm
