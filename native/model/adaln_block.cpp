#include "hitmm/model/adaln_block.h"

#include <torch/torch.h>

#include <cmath>
#include <limits>

#include "dropout.h"
#include "hitmm/core/errors.h"

namespace hitmm {

AdaLayerNormImpl::AdaLayerNormImpl(int64_t dim, int64_t cond_dim) {
  norm = register_module("norm", torch::nn::LayerNorm(
                                     torch::nn::LayerNormOptions({dim}).elementwise_affine(false)));
  modulation = register_module("modulation", torch::nn::Linear(cond_dim, 2 * dim));
  torch::NoGradGuard no_grad;
  modulation->weight.zero_();
  modulation->bias.zero_();
}

torch::Tensor AdaLayerNormImpl::forward(const torch::Tensor& x, const torch::Tensor& c) {
  auto mod = modulation->forward(c).unsqueeze(1);  // [B, C] -> [B, 1, 2D]
  auto parts = mod.chunk(2, -1);                    // scale, shift [B, 1, D]
  return norm->forward(x) * (1 + parts[0]) + parts[1];
}

MultiHeadAttentionImpl::MultiHeadAttentionImpl(int64_t dim, int64_t n_heads, double dropout,
                                               at::Generator dropout_generator)
    : dim_(dim), n_heads_(n_heads), dropout_(dropout), generator_(std::move(dropout_generator)) {
  if (n_heads < 1 || dim % n_heads != 0) {
    throw InvalidArgument("attention: dim " + std::to_string(dim) + " must be a multiple of n_heads " +
                          std::to_string(n_heads));
  }
  q_proj = register_module("q_proj", torch::nn::Linear(dim, dim));
  k_proj = register_module("k_proj", torch::nn::Linear(dim, dim));
  v_proj = register_module("v_proj", torch::nn::Linear(dim, dim));
  out_proj = register_module("out_proj", torch::nn::Linear(dim, dim));
}

torch::Tensor MultiHeadAttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& context,
                                              const torch::Tensor& key_valid) {
  const int64_t batch = query.size(0), lq = query.size(1), lk = context.size(1);
  const int64_t head_dim = dim_ / n_heads_;
  auto heads = [&](const torch::Tensor& t, int64_t length) {
    return t.view({batch, length, n_heads_, head_dim}).transpose(1, 2);  // [B, L, D] -> [B, H, L, Dh]
  };
  auto q = heads(q_proj->forward(query), lq);
  auto k = heads(k_proj->forward(context), lk);
  auto v = heads(v_proj->forward(context), lk);
  auto scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(static_cast<double>(head_dim));  // [B, H, Lq, Lk]
  scores = scores.masked_fill(key_valid.logical_not().view({batch, 1, 1, lk}),
                              -std::numeric_limits<float>::infinity());
  auto weights = seeded_dropout(torch::softmax(scores, -1), dropout_, is_training(), generator_);
  auto out = torch::matmul(weights, v).transpose(1, 2).reshape({batch, lq, dim_});  // [B, H, Lq, Dh] -> [B, Lq, D]
  return out_proj->forward(out);
}

FeedForwardImpl::FeedForwardImpl(int64_t dim, int64_t ff_dim, double dropout, at::Generator dropout_generator)
    : dropout_(dropout), generator_(std::move(dropout_generator)) {
  fc1 = register_module("fc1", torch::nn::Linear(dim, ff_dim));
  fc2 = register_module("fc2", torch::nn::Linear(ff_dim, dim));
}

torch::Tensor FeedForwardImpl::forward(const torch::Tensor& x) {
  auto h = torch::gelu(fc1->forward(x));  // [B, L, ff]
  return fc2->forward(seeded_dropout(h, dropout_, is_training(), generator_));
}

AdaLnBlockImpl::AdaLnBlockImpl(int64_t dim, int64_t n_heads, int64_t ff_dim, int64_t cond_dim, double dropout,
                               at::Generator dropout_generator)
    : dropout_(dropout), generator_(dropout_generator) {
  norm1 = register_module("norm1", AdaLayerNorm(dim, cond_dim));
  attn = register_module("attn", MultiHeadAttention(dim, n_heads, dropout, dropout_generator));
  norm2 = register_module("norm2", AdaLayerNorm(dim, cond_dim));
  ffn = register_module("ffn", FeedForward(dim, ff_dim, dropout, dropout_generator));
}

torch::Tensor AdaLnBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& c,
                                      const torch::Tensor& key_valid) {
  auto h = norm1->forward(x, c);
  auto y = x + seeded_dropout(attn->forward(h, h, key_valid), dropout_, is_training(), generator_);
  return y + seeded_dropout(ffn->forward(norm2->forward(y, c)), dropout_, is_training(), generator_);
}

}  // namespace hitmm
