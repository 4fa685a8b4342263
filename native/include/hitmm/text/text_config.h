// Hyperparameters of the built-in transformer text encoder (see text_transformer.h).
//
//   ids [B, L] int64 -> token embedding [vocab_size, width] + learned positions [max_tokens, width]
//     -> n_layers pre-LN blocks (n_heads heads, FFN ffn_width) -> final LayerNorm
//     -> tokens [B, L, width]; pooling -> sentence [B, width]
//
// Defaults are CPU-sized (width 128, 2 layers, 4 heads). max_tokens = 1 + kMaxCaptionWords, so
// no caption the tokenizer accepts is ever truncated. The paper uses frozen CLIP ViT-L/14 (768-d
// sentence feature) instead; that is the TorchScript option (torchscript_text_encoder.h).
#pragma once
#include <cstdint>
#include <string>

#include "hitmm/text/caption_tokenizer.h"

namespace hitmm {

struct TextEncoderConfig {
  int64_t vocab_size = 1024;  // ids [0, vocab_size); Vocabulary::size() of the vocabulary used
  int64_t width = 128;        // Dt: model width = sentence feature size
  int64_t n_layers = 2;       // transformer blocks
  int64_t n_heads = 4;        // attention heads; width % n_heads == 0
  int64_t ffn_width = 512;    // hidden size of each block's feed-forward network
  int64_t max_tokens = 1 + static_cast<int64_t>(kMaxCaptionWords);  // [CLS] + words
  double dropout = 0.1;          // on attention weights, block outputs and embeddings (training)
  std::string pooling = "mean";  // "mean": masked mean over non-pad tokens; "cls": the [CLS] token

  void validate() const;  // InvalidArgument naming the field and its allowed range

  // {"vocab_size": ..., "width": ..., ...}: every field, always.
  std::string to_json() const;
  // Missing fields keep their defaults; unknown fields, wrong types or values outside the allowed
  // ranges are a FormatError naming source_name and the field.
  static TextEncoderConfig from_json(const std::string& text, const std::string& source_name);
};

bool operator==(const TextEncoderConfig& a, const TextEncoderConfig& b);
inline bool operator!=(const TextEncoderConfig& a, const TextEncoderConfig& b) { return !(a == b); }

}  // namespace hitmm
