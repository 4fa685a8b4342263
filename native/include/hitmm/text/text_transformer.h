// The built-in text encoder network, trained together with the generator.
//
//   ids [B, L] int64 ([CLS] w1 ... [PAD]; see token_batch.h)
//     -> token_embedding(ids) + position_embedding[:L]   [B, L, Dt]   (Dt = config.width)
//     -> n_layers x TextEncoderLayer (pre-LN: x += attn(norm1(x)); x += ffn(norm2(x)))
//     -> final_norm -> tokens [B, L, Dt], zero at [PAD]
//     -> pooling: "mean" over non-pad tokens (including [CLS]) or position 0 ("cls": the [CLS]
//        that make_token_batch puts first) -> [B, Dt]
//
// Attention ignores [PAD] keys (key_padding_mask), so a caption's features do not depend on how
// much padding its batch adds (up to float rounding).
// Weights are initialised from the explicit `seed` (normal(0, 0.02) for matrices and embeddings,
// zero biases, unit LayerNorm gains), not from the global generator. Dropout masks in training
// draw from libtorch's global generator: seed it with torch::manual_seed for reproducible runs.
//
// Example:
//   hitmm::TextEncoderConfig config;
//   config.vocab_size = vocabulary.size();
//   hitmm::TextTransformer encoder(config, /*seed=*/7);
//   auto batch = hitmm::make_token_batch(vocabulary, captions, config.max_tokens);
//   auto features = encoder->forward(batch.ids);   // features.sentence [B, 128]
#pragma once
#include <torch/nn/module.h>
#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/dropout.h>
#include <torch/nn/modules/embedding.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

#include "hitmm/text/text_config.h"

namespace hitmm {

struct TextFeatures {
  torch::Tensor sentence;      // [B, Dt] float32, the condition of the generator
  torch::Tensor tokens;        // [B, L, Dt] float32, zero at padding
  torch::Tensor padding_mask;  // [B, L] bool, true at [PAD]
};

// One pre-LN transformer encoder block.
class TextEncoderLayerImpl : public torch::nn::Module {
 public:
  explicit TextEncoderLayerImpl(const TextEncoderConfig& config);

  // x [B, L, Dt], padding_mask [B, L] bool (true = ignore this key) -> [B, L, Dt]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& padding_mask);

  torch::nn::LayerNorm norm1{nullptr};
  torch::nn::MultiheadAttention attention{nullptr};
  torch::nn::LayerNorm norm2{nullptr};
  torch::nn::Linear ffn_in{nullptr};
  torch::nn::Linear ffn_out{nullptr};
  torch::nn::Dropout dropout{nullptr};
};
TORCH_MODULE(TextEncoderLayer);

class TextTransformerImpl : public torch::nn::Module {
 public:
  TextTransformerImpl(const TextEncoderConfig& config, uint64_t seed);

  // ids [B, L] int64 with 1 <= L <= max_tokens, every id in [0, vocab_size) and at least one
  // non-pad id per row; InvalidArgument naming "ids" otherwise.
  TextFeatures forward(const torch::Tensor& ids);

  const TextEncoderConfig& config() const { return config_; }
  int64_t dim() const { return config_.width; }

  torch::nn::Embedding token_embedding{nullptr};
  torch::Tensor position_embedding;  // [max_tokens, Dt]
  torch::nn::Dropout embedding_dropout{nullptr};
  torch::nn::ModuleList layers{nullptr};
  torch::nn::LayerNorm final_norm{nullptr};

 private:
  void check_ids(const torch::Tensor& ids) const;
  void init_parameters(uint64_t seed);

  TextEncoderConfig config_;
};
TORCH_MODULE(TextTransformer);

}  // namespace hitmm
