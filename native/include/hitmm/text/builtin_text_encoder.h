// The built-in text encoder: a Vocabulary plus a TextTransformer, trained with the generator.
//
//   texts [B] -> make_token_batch(vocabulary, texts, config.max_tokens) -> ids [B, L]
//     -> TextTransformer -> sentence [B, Dt] (encode) and tokens [B, L, Dt] + mask (features)
//
// encode / features run in the caller's modes: gradients flow when grad mode is on (training the
// generator end to end) and dropout is active after network()->train(). For generation open
// c10::InferenceMode and call network()->eval() first.
//
// save / load: one torch archive holding {"format": "hitmm.builtin_text_encoder", "version": 1,
// "config": TextEncoderConfig JSON, "vocabulary": Vocabulary JSON} and the network's weights
// under their module names (token_embedding.weight, layers.0.attention.in_proj_weight, ...).
//
// Example:
//   auto vocabulary = hitmm::Vocabulary::build(training_captions, {/*min_count=*/2});
//   hitmm::TextEncoderConfig config;
//   config.vocab_size = vocabulary.size();
//   hitmm::BuiltinTextEncoder text(vocabulary, config, /*seed=*/7);
//   optimizer.add_param_group({text.network()->parameters()});
//   auto cond = text.encode(captions);   // [B, 128]
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hitmm/text/text_config.h"
#include "hitmm/text/text_encoder.h"
#include "hitmm/text/text_transformer.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

class BuiltinTextEncoder : public TextEncoder {
 public:
  static constexpr const char* kFormat = "hitmm.builtin_text_encoder";
  static constexpr int kVersion = 1;

  // InvalidArgument when config is invalid or config.vocab_size != vocabulary.size().
  BuiltinTextEncoder(Vocabulary vocabulary, const TextEncoderConfig& config, uint64_t seed);

  std::string kind() const override { return "builtin"; }
  int64_t dim() const override { return network_->dim(); }
  const Vocabulary& vocabulary() const override { return vocabulary_; }
  int64_t max_tokens() const override { return network_->config().max_tokens; }
  bool pad_to_max_tokens() const override { return false; }
  const TextEncoderConfig& config() const { return network_->config(); }

  torch::Tensor encode_tokens(const TokenBatch& batch) override;  // [B, Dt]
  TextFeatures features(const std::vector<std::string>& texts);   // sentence, tokens, mask

  TextTransformer& network() { return network_; }
  const TextTransformer& network() const { return network_; }

  void save(const std::string& path) const;  // IoError naming the path
  // IoError when the file cannot be read; FormatError naming the path when it is not a
  // builtin text encoder archive of this version or its contents do not match.
  static BuiltinTextEncoder load(const std::string& path);

 private:
  Vocabulary vocabulary_;
  TextTransformer network_;
};

}  // namespace hitmm
