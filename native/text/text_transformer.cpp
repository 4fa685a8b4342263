#include "hitmm/text/text_transformer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/nn/functional/activation.h>

#include "hitmm/core/errors.h"
#include "hitmm/text/vocabulary.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {


}  // namespace

TextEncoderLayerImpl::TextEncoderLayerImpl(const TextEncoderConfig& config) {
  config.validate();
  const int64_t D = config.width;
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  attention = register_module(
      "attention",
      torch::nn::MultiheadAttention(
          torch::nn::MultiheadAttentionOptions(D, config.n_heads).dropout(config.dropout)));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  ffn_in = register_module("ffn_in", torch::nn::Linear(D, config.ffn_width));
  ffn_out = register_module("ffn_out", torch::nn::Linear(config.ffn_width, D));
  dropout = register_module("dropout", torch::nn::Dropout(config.dropout));
}

torch::Tensor TextEncoderLayerImpl::forward(const torch::Tensor& x,
                                            const torch::Tensor& padding_mask) {
  auto h = norm1(x).transpose(0, 1);  // [L, B, Dt]: the C++ attention is sequence-first
  auto attended = std::get<0>(attention(h, h, h, padding_mask, /*need_weights=*/false));
  auto y = x + dropout(attended.transpose(0, 1));   // [B, L, Dt]
  auto f = ffn_out(torch::gelu(ffn_in(norm2(y))));  // [B, L, ffn_width] -> [B, L, Dt]
  return y + dropout(f);
}

TextTransformerImpl::TextTransformerImpl(const TextEncoderConfig& config, uint64_t seed)
    : config_(config) {
  config_.validate();
  const int64_t D = config_.width;
  token_embedding = register_module("token_embedding", torch::nn::Embedding(config_.vocab_size, D));
  position_embedding =
      register_parameter("position_embedding", torch::zeros({config_.max_tokens, D}));
  embedding_dropout = register_module("embedding_dropout", torch::nn::Dropout(config_.dropout));
  layers = register_module("layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < config_.n_layers; ++i) layers->push_back(TextEncoderLayer(config_));
  final_norm =
      register_module("final_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  init_parameters(seed);
}

void TextTransformerImpl::init_parameters(uint64_t seed) {
  torch::NoGradGuard no_grad;
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  for (auto& p : parameters()) {
    if (p.dim() >= 2) {
      p.normal_(0.0, 0.02, generator);
    } else {
      p.zero_();
    }
  }
  for (auto& m : modules(/*include_self=*/false)) {
    if (auto* norm = m->as<torch::nn::LayerNorm>()) norm->weight.fill_(1.0);
  }
}

void TextTransformerImpl::check_ids(const torch::Tensor& ids) const {
  if (!ids.defined() || ids.dim() != 2 || ids.scalar_type() != torch::kInt64) {
    throw InvalidArgument(
        "ids: must be an int64 tensor [B, L], got " +
        (ids.defined() ? shape_string(ids) + " " + std::string(c10::toString(ids.scalar_type()))
                       : std::string("an undefined tensor")));
  }
  const int64_t B = ids.size(0);
  const int64_t L = ids.size(1);
  if (B < 1 || L < 1 || L > config_.max_tokens) {
    throw InvalidArgument("ids: shape " + shape_string(ids) +
                          " is not allowed: B >= 1 and L in [1, " +
                          std::to_string(config_.max_tokens) + "] (max_tokens)");
  }
  const int64_t lo = ids.min().item<int64_t>();
  const int64_t hi = ids.max().item<int64_t>();
  if (lo < 0 || hi >= config_.vocab_size) {
    throw InvalidArgument("ids: values [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "] are outside the allowed range [0, " +
                          std::to_string(config_.vocab_size - 1) + "] (vocab_size)");
  }
  if (ids.ne(kPadId).any(1).logical_not().any().item<bool>()) {
    throw InvalidArgument("ids: a row holds only [PAD]; every caption needs at least [CLS]");
  }
}

TextFeatures TextTransformerImpl::forward(const torch::Tensor& ids) {
  check_ids(ids);
  const int64_t L = ids.size(1);
  TextFeatures out;
  out.padding_mask = ids.eq(kPadId);                                   // [B, L]
  auto x = token_embedding(ids) + position_embedding.narrow(0, 0, L);  // [B, L, Dt]
  x = embedding_dropout(x);
  for (const auto& layer : *layers) {
    x = layer->as<TextEncoderLayer>()->forward(x, out.padding_mask);  // [B, L, Dt]
  }
  auto keep = out.padding_mask.logical_not().unsqueeze(-1).to(x.scalar_type());  // [B, L, 1]
  out.tokens = final_norm(x) * keep;                                             // [B, L, Dt]
  if (config_.pooling == "cls") {
    out.sentence = out.tokens.select(1, 0);  // [B, Dt]
  } else {
    out.sentence = out.tokens.sum(1) / keep.sum(1);  // [B, Dt]
  }
  return out;
}

}  // namespace hitmm
