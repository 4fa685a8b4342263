#include "hitmm/model/tmt.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/crossover.h"
#include "model_checks.h"

namespace hitmm {

TmtBlockImpl::TmtBlockImpl(const TmtConfig& c, at::Generator dropout_generator) {
  temporal = register_module(
      "temporal", AdaLnBlock(c.latent, c.heads, c.ff, c.latent, c.dropout, dropout_generator));
  interactive = register_module(
      "interactive", InteractiveAttention(c.latent, c.heads, c.ff, c.latent, c.dropout, dropout_generator));
}

torch::Tensor TmtBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& c, const torch::Tensor& real,
                                    const torch::Tensor& stream_valid) {
  return interactive->forward(temporal->forward(x, c, real), c, stream_valid);
}

TmtImpl::TmtImpl(const TmtConfig& config)
    : config_(config), dropout_generator_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  config_.validate();
  const auto& c = config_;
  token_emb = register_module("token_emb", torch::nn::Embedding(c.vocab_size(), c.latent));
  pe = register_module("pe", IdentityPe(c.latent, c.max_tokens));
  cond_proj = register_module("cond_proj", torch::nn::Linear(c.cond_dim, c.latent));
  null_cond = register_parameter("null_cond", torch::randn({c.cond_dim}) * 0.02);
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.layers; ++i) {
    block_list_.push_back(TmtBlock(c, dropout_generator_));
    blocks->push_back(block_list_.back());
  }
  final_norm = register_module("final_norm", AdaLayerNorm(c.latent, c.latent));
  head = register_module("head", torch::nn::Linear(c.latent, c.n_codes));
  torch::NoGradGuard no_grad;
  token_emb->weight.normal_(0.0, 0.02);
}

void TmtImpl::set_dropout_seed(uint64_t seed) { dropout_generator_.set_current_seed(seed); }

torch::Tensor TmtImpl::forward(const torch::Tensor& tokens, const torch::Tensor& lengths, const torch::Tensor& cond,
                               const torch::Tensor& drop_cond, const torch::Tensor& swap) {
  if (!tokens.defined() || tokens.scalar_type() != torch::kLong || tokens.dim() != 2 || tokens.size(1) % 2 != 0 ||
      tokens.size(1) > config_.max_tokens) {
    throw InvalidArgument("tokens must be an int64 tensor of shape [B, 2n] with 2n even and <= max_tokens = " +
                          std::to_string(config_.max_tokens) + ", got " + shape_string(tokens));
  }
  const int64_t batch = tokens.size(0), length = tokens.size(1), n = length / 2;
  expect_lengths(lengths, batch, n);
  expect_cond(cond, batch, config_.cond_dim);
  expect_swap(swap, batch);
  auto real = interleaved_real_mask(lengths, length);                               // [B, 2n]
  expect_range(tokens.masked_select(real), 0, config_.mask_id(), "tokens (real positions)");
  auto input = tokens.masked_fill(real.logical_not(), config_.pad_id());           // [B, 2n]
  auto stream_valid = torch::arange(n, lengths.options()).unsqueeze(0).lt(lengths.unsqueeze(1));  // [B, n]

  auto x = pe->forward(token_emb->forward(input), swap);                           // [B, 2n, D]
  auto c = torch::silu(cond_proj->forward(apply_cond_drop(cond, drop_cond, null_cond)));  // [B, D]
  for (auto& block : block_list_) x = block->forward(x, c, real, stream_valid);
  return head->forward(final_norm->forward(x, c));                                 // [B, 2n, n_codes]
}

torch::Tensor TmtImpl::guided_logits(const torch::Tensor& tokens, const torch::Tensor& lengths,
                                     const torch::Tensor& cond, double scale, const torch::Tensor& swap) {
  expect_shape(cond, {-1, config_.cond_dim}, "cond");
  auto logits2 = forward(cfg_double(tokens), cfg_double(lengths), cfg_double(cond), cfg_drop_mask(cond.size(0)),
                         cfg_double(swap));  // [2B, 2n, n_codes]
  return cfg_combine(logits2, scale);       // [B, 2n, n_codes]
}

}  // namespace hitmm
