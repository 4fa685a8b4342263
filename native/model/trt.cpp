#include "hitmm/model/trt.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/crossover.h"
#include "model_checks.h"

namespace hitmm {

namespace {

void expect_layer_tokens(const torch::Tensor& tokens, int64_t max_tokens, int64_t n_quantizers) {
  if (!tokens.defined() || tokens.scalar_type() != torch::kLong || tokens.dim() != 3 || tokens.size(1) % 2 != 0 ||
      tokens.size(1) > max_tokens || tokens.size(2) < 1 || tokens.size(2) > n_quantizers) {
    throw InvalidArgument("tokens must be an int64 tensor of shape [B, 2n, Q'] with 2n even and <= " +
                          std::to_string(max_tokens) + ", 1 <= Q' <= " + std::to_string(n_quantizers) + ", got " +
                          shape_string(tokens));
  }
}

void expect_layer(const torch::Tensor& layer, int64_t batch, int64_t n_quantizers) {
  if (!layer.defined() || layer.scalar_type() != torch::kLong) {
    throw InvalidArgument("layer must be an int64 tensor of shape [B], got " + shape_string(layer));
  }
  expect_shape(layer, {batch}, "layer");
  expect_range(layer, 1, n_quantizers - 1, "layer");
}

}  // namespace

torch::Tensor residual_targets(const torch::Tensor& tokens, const torch::Tensor& layer, const torch::Tensor& lengths) {
  if (!tokens.defined() || tokens.scalar_type() != torch::kLong || tokens.dim() != 3 || tokens.size(1) % 2 != 0) {
    throw InvalidArgument("tokens must be an int64 tensor of shape [B, 2n, Q], got " + shape_string(tokens));
  }
  const int64_t batch = tokens.size(0), length = tokens.size(1);
  expect_layer(layer, batch, tokens.size(2));
  expect_lengths(lengths, batch, length / 2);
  auto index = layer.view({batch, 1, 1}).expand({batch, length, 1});
  auto target = tokens.gather(2, index).squeeze(2);                          // [B, 2n]
  return target.masked_fill(interleaved_real_mask(lengths, length).logical_not(), -1);
}

TrtImpl::TrtImpl(const TrtConfig& config)
    : config_(config), dropout_generator_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  config_.validate();
  const auto& c = config_;
  token_emb = register_parameter("token_emb", torch::randn({c.n_quantizers, c.n_codes, c.latent}) * 0.02);
  layer_emb = register_module("layer_emb", torch::nn::Embedding(c.n_quantizers, c.latent));
  pe = register_module("pe", IdentityPe(c.latent, c.max_tokens));
  cond_proj = register_module("cond_proj", torch::nn::Linear(c.cond_dim, c.latent));
  null_cond = register_parameter("null_cond", torch::randn({c.cond_dim}) * 0.02);
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.layers; ++i) {
    block_list_.push_back(AdaLnBlock(c.latent, c.heads, c.ff, c.latent, c.dropout, dropout_generator_));
    blocks->push_back(block_list_.back());
  }
  final_norm = register_module("final_norm", AdaLayerNorm(c.latent, c.latent));
  head_proj = register_module("head_proj", torch::nn::Linear(c.latent, c.latent));
  head_bias = register_parameter("head_bias", torch::zeros({c.n_quantizers, c.n_codes}));
  torch::NoGradGuard no_grad;
  layer_emb->weight.normal_(0.0, 0.02);
}

void TrtImpl::set_dropout_seed(uint64_t seed) { dropout_generator_.set_current_seed(seed); }

torch::Tensor TrtImpl::sample_layers(int64_t batch, const at::Generator& generator) const {
  return at::randint(1, config_.top_layer() + 1, {batch}, generator, torch::TensorOptions().dtype(torch::kLong));
}

torch::Tensor TrtImpl::forward(const torch::Tensor& tokens, const torch::Tensor& layer, const torch::Tensor& lengths,
                               const torch::Tensor& cond, const torch::Tensor& drop_cond, const torch::Tensor& swap) {
  const auto& c = config_;
  expect_layer_tokens(tokens, c.max_tokens, c.n_quantizers);
  const int64_t batch = tokens.size(0), length = tokens.size(1), n_given = tokens.size(2);
  expect_layer(layer, batch, c.n_quantizers);
  expect_lengths(lengths, batch, length / 2);
  expect_cond(cond, batch, c.cond_dim);
  expect_swap(swap, batch);
  expect_range(tokens, -1, c.n_codes - 1, "tokens");
  auto real = interleaved_real_mask(lengths, length);  // [B, 2n]

  // Sum of the embeddings of layers j < q at real positions.
  auto j = torch::arange(n_given, torch::kLong).view({1, 1, n_given});                       // [1, 1, Q']
  auto use = tokens.ge(0).logical_and(j.lt(layer.view({batch, 1, 1}))).logical_and(real.unsqueeze(2));  // [B, 2n, Q']
  auto flat = (j * c.n_codes + tokens.clamp_min(0)).reshape({-1});                          // [B * 2n * Q']
  auto emb = token_emb.view({c.n_quantizers * c.n_codes, c.latent}).index_select(0, flat)
                 .view({batch, length, n_given, c.latent});                                   // [B, 2n, Q', D]
  auto x = (emb * use.unsqueeze(3).to(emb.dtype())).sum(2);                                   // [B, 2n, D]
  x = pe->forward(x, swap);

  auto cond_vec = cond_proj->forward(apply_cond_drop(cond, drop_cond, null_cond));            // [B, D]
  auto layer_vec = layer_emb->forward(layer);                                                 // [B, D]
  auto h = torch::cat({cond_vec.unsqueeze(1), layer_vec.unsqueeze(1), x}, 1);                 // [B, 2 + 2n, D]
  auto valid = torch::cat({torch::ones({batch, 2}, real.options()), real}, 1);                 // [B, 2 + 2n]
  auto ctx = torch::silu(cond_vec + layer_vec);                                               // [B, D]
  for (auto& block : block_list_) h = block->forward(h, ctx, valid);
  auto out = head_proj->forward(final_norm->forward(h, ctx).narrow(1, 2, length));            // [B, 2n, D]
  auto weights = token_emb.index_select(0, layer);                                            // [B, n_codes, D]
  return torch::bmm(out, weights.transpose(1, 2)) + head_bias.index_select(0, layer).unsqueeze(1);  // [B, 2n, n_codes]
}

torch::Tensor TrtImpl::guided_logits(const torch::Tensor& tokens, const torch::Tensor& layer,
                                     const torch::Tensor& lengths, const torch::Tensor& cond, double scale,
                                     const torch::Tensor& swap) {
  expect_shape(cond, {-1, config_.cond_dim}, "cond");
  auto logits2 = forward(cfg_double(tokens), cfg_double(layer), cfg_double(lengths), cfg_double(cond),
                         cfg_drop_mask(cond.size(0)), cfg_double(swap));  // [2B, 2n, n_codes]
  return cfg_combine(logits2, scale);
}

}  // namespace hitmm
