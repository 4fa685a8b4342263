// Temporal Masked Transformer (TMT): predicts the base-layer codes of BOTH persons on one
// interleaved timeline [a_0 b_0 a_1 b_1 ... PAD] (see crossover.h).
//
//   tokens [B, 2n] (codes / [MASK]; pads ignored) -> token_emb [B, 2n, D] -> + identity PE
//   cond [B, Dt] -> null embedding where dropped -> cond_proj -> SiLU -> c [B, D]
//   layers x TmtBlock:  temporal: AdaLN self-attention over all 2n tokens (key padding) + FFN
//                       interactive: per-person self + shared cross attention + FFN (both AdaLN)
//   final_norm(., c) -> head -> logits [B, 2n, n_codes]
//
// Usage (training):
//   hitmm::Tmt tmt(hitmm::TmtConfig::default_config());
//   auto masked = hitmm::mask_for_training(tokens, lengths, cfg.n_codes, gen);
//   auto drop = hitmm::sample_cond_drop(B, cfg.cond_drop_prob, gen);
//   auto logits = tmt(masked.input, lengths, cond, drop, swap);
//   auto loss = hitmm::masked_cross_entropy(logits, tokens, masked.selected);
// lengths are per-person token lengths n_b (the sample has 2 * n_b real tokens). Weight init
// uses libtorch's global generator (call torch::manual_seed before construction for
// reproducible weights); dropout draws from the model's own generator (set_dropout_seed).
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/embedding.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

#include <vector>

#include "hitmm/model/adaln_block.h"
#include "hitmm/model/identity_pe.h"
#include "hitmm/model/interactive_attention.h"
#include "hitmm/model/tmt_config.h"

namespace hitmm {

class TmtBlockImpl : public torch::nn::Module {
 public:
  TmtBlockImpl(const TmtConfig& config, at::Generator dropout_generator);
  // x [B, 2n, D], c [B, D], real [B, 2n] bool, stream_valid [B, n] bool -> [B, 2n, D]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& c, const torch::Tensor& real,
                        const torch::Tensor& stream_valid);

  AdaLnBlock temporal{nullptr};
  InteractiveAttention interactive{nullptr};
};
TORCH_MODULE(TmtBlock);

class TmtImpl : public torch::nn::Module {
 public:
  explicit TmtImpl(const TmtConfig& config);

  // tokens [B, 2n] int64: codes or [MASK] at the 2 * n_b real positions (pad positions may hold
  // anything; they are read as [PAD]); lengths [B] int64 n_b in [1, n]; cond [B, cond_dim] float;
  // drop_cond [B] bool (true = null condition) or undefined; swap [B] bool or undefined.
  // -> logits [B, 2n, n_codes]. InvalidArgument naming the argument on a bad shape or value.
  torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& lengths, const torch::Tensor& cond,
                        const torch::Tensor& drop_cond = torch::Tensor(),
                        const torch::Tensor& swap = torch::Tensor());

  // CFG logits uncond + scale * (cond - uncond) from one forward over the doubled batch.
  torch::Tensor guided_logits(const torch::Tensor& tokens, const torch::Tensor& lengths, const torch::Tensor& cond,
                              double scale, const torch::Tensor& swap = torch::Tensor());

  void set_dropout_seed(uint64_t seed);
  const TmtConfig& config() const { return config_; }

  torch::nn::Embedding token_emb{nullptr};  // [n_codes + 2, D]: codes, [MASK], [PAD]
  IdentityPe pe{nullptr};
  torch::nn::Linear cond_proj{nullptr};     // [Dt] -> [D]
  torch::Tensor null_cond;                  // parameter [Dt]: the dropped condition
  torch::nn::ModuleList blocks{nullptr};    // of TmtBlock
  AdaLayerNorm final_norm{nullptr};
  torch::nn::Linear head{nullptr};          // [D] -> [n_codes]

 private:
  TmtConfig config_;
  at::Generator dropout_generator_;
  std::vector<TmtBlock> block_list_;
};
TORCH_MODULE(Tmt);

}  // namespace hitmm
