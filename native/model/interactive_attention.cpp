#include "hitmm/model/interactive_attention.h"

#include <torch/torch.h>

#include "dropout.h"

namespace hitmm {

InteractiveAttentionImpl::InteractiveAttentionImpl(int64_t dim, int64_t n_heads, int64_t ff_dim, int64_t cond_dim,
                                                   double dropout, at::Generator dropout_generator)
    : dropout_(dropout), generator_(dropout_generator) {
  norm_self = register_module("norm_self", AdaLayerNorm(dim, cond_dim));
  self_attn = register_module("self_attn", MultiHeadAttention(dim, n_heads, dropout, dropout_generator));
  norm_cross = register_module("norm_cross", AdaLayerNorm(dim, cond_dim));
  cross_attn = register_module("cross_attn", MultiHeadAttention(dim, n_heads, dropout, dropout_generator));
  norm_ff = register_module("norm_ff", AdaLayerNorm(dim, cond_dim));
  ffn = register_module("ffn", FeedForward(dim, ff_dim, dropout, dropout_generator));
}

torch::Tensor InteractiveAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& c,
                                                const torch::Tensor& stream_valid) {
  const int64_t batch = x.size(0), n = x.size(1) / 2, dim = x.size(2);
  auto pairs = x.reshape({batch, n, 2, dim});                             // [B, 2n, D] -> [B, n, 2, D]
  auto s = torch::cat({pairs.select(2, 0), pairs.select(2, 1)}, 0);    // [2B, n, D]
  auto c2 = torch::cat({c, c}, 0);                                     // [2B, C]
  auto valid2 = torch::cat({stream_valid, stream_valid}, 0);           // [2B, n]
  auto drop = [&](const torch::Tensor& t) { return seeded_dropout(t, dropout_, is_training(), generator_); };

  auto h = norm_self->forward(s, c2);
  s = s + drop(self_attn->forward(h, h, valid2));
  auto halves = s.chunk(2, 0);
  auto other = torch::cat({halves[1], halves[0]}, 0);                  // [2B, n, D]: the other person
  s = s + drop(cross_attn->forward(norm_cross->forward(s, c2), norm_cross->forward(other, c2), valid2));
  s = s + drop(ffn->forward(norm_ff->forward(s, c2)));

  halves = s.chunk(2, 0);
  return torch::stack({halves[0], halves[1]}, 2).reshape({batch, 2 * n, dim});  // [B, n, 2, D] -> [B, 2n, D]
}

}  // namespace hitmm
