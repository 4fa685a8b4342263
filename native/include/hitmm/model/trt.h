// Temporal Residual Transformer (TRT): given the interleaved tokens of layers 0..q-1, predicts
// layer q (1 <= q <= V = n_quantizers - 1) at every real position, one pass per layer.
//
//   tokens [B, 2n, Q'] int64 (-1 = absent; Q' <= Q; layers >= q are ignored)
//     -> sum over j < q of token_emb[j][tokens[..., j]]   [B, 2n, D]   (absent entries add 0)
//     -> + identity PE (over the 2n motion tokens only)
//   prefix: [cond token = cond_proj(cond'), layer token = layer_emb(q)]   [B, 2, D]
//   sequence [B, 2 + 2n, D] -> layers x AdaLnBlock (AdaLN on c = SiLU(cond_proj(cond') + layer_emb(q)),
//     key padding over the pads) -> final_norm -> drop the prefix -> head_proj [B, 2n, D]
//   logits[b] = head_proj(h) . token_emb[q_b]^T + head_bias[q_b]       [B, 2n, n_codes]
// The output head of layer q is tied to layer q's token embedding (MoMask style); head_proj
// and head_bias are its only own weights. The TRT blocks are temporal AdaLN blocks over the
// whole interleaved sequence (the interactive split is the TMT's). cond' is the null embedding
// where drop_cond is true (20% in training, for CFG).
// Training: q = sample_layers(B, gen); logits = trt(tokens, q, lengths, cond, drop, swap);
//   loss = masked_cross_entropy(logits, residual_targets(tokens, q, lengths), real mask).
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
#include "hitmm/model/tmt_config.h"

namespace hitmm {

// Layer q of tokens [B, 2n, Q] for each sample: [B, 2n] int64, -1 at pads (and where absent).
torch::Tensor residual_targets(const torch::Tensor& tokens, const torch::Tensor& layer, const torch::Tensor& lengths);

class TrtImpl : public torch::nn::Module {
 public:
  explicit TrtImpl(const TrtConfig& config);

  // tokens [B, 2n, Q'] int64 in [-1, n_codes); layer [B] int64 in [1, Q - 1]; lengths [B] n_b;
  // cond [B, cond_dim]; drop_cond / swap [B] bool or undefined -> logits [B, 2n, n_codes].
  torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& layer, const torch::Tensor& lengths,
                        const torch::Tensor& cond, const torch::Tensor& drop_cond = torch::Tensor(),
                        const torch::Tensor& swap = torch::Tensor());

  torch::Tensor guided_logits(const torch::Tensor& tokens, const torch::Tensor& layer, const torch::Tensor& lengths,
                              const torch::Tensor& cond, double scale, const torch::Tensor& swap = torch::Tensor());

  // Training layers q ~ U{1, ..., Q - 1}: [B] int64.
  torch::Tensor sample_layers(int64_t batch, const at::Generator& generator) const;

  void set_dropout_seed(uint64_t seed);
  const TrtConfig& config() const { return config_; }

  torch::Tensor token_emb;                  // parameter [Q, n_codes, D]
  torch::nn::Embedding layer_emb{nullptr};  // [Q, D]: the layer-indicator token
  IdentityPe pe{nullptr};
  torch::nn::Linear cond_proj{nullptr};     // [Dt] -> [D]
  torch::Tensor null_cond;                  // parameter [Dt]
  torch::nn::ModuleList blocks{nullptr};    // of AdaLnBlock
  AdaLayerNorm final_norm{nullptr};
  torch::nn::Linear head_proj{nullptr};     // [D] -> [D]
  torch::Tensor head_bias;                  // parameter [Q, n_codes]

 private:
  TrtConfig config_;
  at::Generator dropout_generator_;
  std::vector<AdaLnBlock> block_list_;
};
TORCH_MODULE(Trt);

}  // namespace hitmm
